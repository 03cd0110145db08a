// Static equilibrium reached with damping (Time integration/Damping). A
// stack of two elastic boxes (each 0.5 m x 0.25 m, E = 1 MPa, nu = 0.3,
// rho = 1000 kg/m^3, frictionless contact between them and with the floor)
// released at rest under gravity g = 9.81 m/s^2, damped for 1 s, must come
// to rest in the state of a bar of height H = 0.5 m in uniaxial stress
// under its weight (plane strain, E' = E / (1 - nu^2)): displacement
// u(y) = rho g (H y - y^2 / 2) / E', so with d = rho g H^2 / (3 E') the
// centre of mass of the pair sinks by d, that of the lower box by 5/8 d and
// that of the upper box by 11/8 d; the strain energy is half the work of
// gravity, s = M g d / 2, and the rest, M g d / 2, is dissipated: the
// gravity_work column equals W from the centres of mass, and the
// energy_balance column (E + dissipated - contact and gravity work - E0,
// over the largest E) closes to round-off explicit, where the error of
// the staggered update is the leapfrog_dissipation column (measured
// -0.37 % of W: the scheme gains that energy), and to 0.1 % implicit
// (0.05 %). Viscous
// damping (c = 200 1/s, near critical for the first mode), explicit and
// implicit (theta = 1/2, 10 dt_exp); the remaining kinetic energy is below
// 1e-6 M g d.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit       log(argc, argv);
  constexpr int    dim = 2;
  constexpr double g = 9.81, rho = 1000, E = 1e6, nu = 0.3, H = 0.5;
  const double     d = rho * g * H * H / (3 * E / (1 - nu * nu));
  for (const std::string integrator : {"explicit", "implicit"})
    {
      const std::string name = "damping_01_" + integrator;
      write_resting_box(name,
                        integrator,
                        0,
                        0,
                        true,
                        "  set Damping = viscous\n"
                        "  set Damping coefficient = 200");
      gmpm::parameters::RunParameters<dim> prm;
      prm.read(name + ".prm");
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const auto start =
        gmpm::measure_grain_motion(simulator.material_points(), 2);
      while (simulator.advance())
        ;
      const auto end =
        gmpm::measure_grain_motion(simulator.material_points(), 2);
      const gmpm::EnergyBalance<dim> e = simulator.energy_balance();
      const double                   M = end[0].mass + end[1].mass;
      double                         W = 0;
      for (unsigned int i = 0; i < 2; ++i)
        W += end[i].mass * (prm.time.gravity *
                            (end[i].centre_of_mass - start[i].centre_of_mass));
      const double dy_lower =
        end[0].centre_of_mass[1] - start[0].centre_of_mass[1];
      const double dy_upper =
        end[1].centre_of_mass[1] - start[1].centre_of_mass[1];
      const double dy = (end[0].mass * dy_lower + end[1].mass * dy_upper) / M;
      const StatisticsTable statistics(name + "/statistics.csv");
      deallog << integrator << ":" << std::endl;
      deallog << "  rows read: " << check(statistics.size() > 100) << std::endl;
      deallog << "  sag of the pair / d = " << -dy / d
              << ", within 2 % of 1: " << check(std::abs(-dy / d - 1) < 0.02)
              << std::endl;
      deallog << "  sag of the lower box / d = " << -dy_lower / d
              << ", within 3 % of 5/8: "
              << check(std::abs(-dy_lower / d / 0.625 - 1) < 0.03) << std::endl;
      deallog << "  sag of the upper box / d = " << -dy_upper / d
              << ", within 3 % of 11/8: "
              << check(std::abs(-dy_upper / d / 1.375 - 1) < 0.03) << std::endl;
      deallog << "  kinetic energy / (M g d) below 1e-6: "
              << check(e.particle_kinetic < 1e-6 * M * g * d) << std::endl;
      deallog << "  strain energy / W = " << e.strain / W
              << ", within 3 % of 1/2: "
              << check(std::abs(e.strain / W / 0.5 - 1) < 0.03) << std::endl;
      const double damping = statistics.back("damping_dissipation");
      const double gravity = statistics.back("gravity_work");
      const double balance = statistics.back("energy_balance");
      deallog << "  damping_dissipation / W = " << damping / W << std::endl;
      deallog << "  gravity_work column / W = 1 to 1e-9: "
              << check(std::abs(gravity / W - 1) < 1e-9) << std::endl;
      if (integrator == "explicit")
        {
          // The staggered update's error is booked, so the ledger closes to
          // round-off; its size is that of the balance before it was.
          deallog << "  leapfrog_dissipation / W = "
                  << statistics.back("leapfrog_dissipation") / W << std::endl;
          deallog << "  |energy_balance| below 1e-12: "
                  << check(std::abs(balance) < 1e-12) << std::endl;
        }
      else
        deallog << "  energy_balance = " << balance
                << ", below 0.001: " << check(std::abs(balance) < 0.001)
                << std::endl;
    }
}
