// A free bar of 20 strips (one cell wide each) bonded by unbreakable bonds,
// 1 m x 0.1 m, E = 1 MPa, nu = 0.3, rho = 1000 kg/m^3, cells of 0.05 m,
// started in its first free-free axial mode: each strip moves at
// V cos(pi xi / L), xi its centre's distance from the left end, V = 0.01
// m/s. The bar is in uniaxial plane-strain stress, c = sqrt(E' / rho) with
// E' = E / (1 - nu^2), and the mode's period is T = 2 L / c = 60.3 ms.
// Over four periods, explicit (alpha = 0.25) and implicit (theta = 1/2,
// 5 dt_exp): the total energy never exceeds E0 by more than 1 % (the
// explicit bonded bar used to grow exponentially after one period), the
// kinetic energy has its first minimum at T / 4 within 5 % (all of the
// energy is strain energy then), the energy left after four periods is
// printed, and the bonds all hold.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <sstream>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr int          dim      = 2;
  constexpr unsigned int n_strips = 20;
  constexpr double       L = 1.0, x0 = 0.2, V = 0.01;

  std::string
  scene(const std::string &name, const std::string &integrator)
  {
    std::ostringstream s;
    s << R"(
subsection Geometry
  set Upper corner = 1.4, 0.3
  set Number of cells = 28, 6
end
)" << elastic_material("bar", "1e6")
      << R"(
subsection Contact
  set Bond strength = 1e12
end
subsection Grains
  set Number of grains = )"
      << n_strips << "\n  set Points per cell = 2\n";
    const double w = L / n_strips;
    for (unsigned int i = 0; i < n_strips; ++i)
      {
        const double xi = (i + 0.5) * w;
        s << "  subsection Grain " << i + 1 << "\n"
          << "    set Shape = box\n"
          << "    set Lower corner = " << x0 + i * w << ", 0.1\n"
          << "    set Upper corner = " << x0 + (i + 1) * w << ", 0.2\n"
          << "    set Material = bar\n"
          << "    set Velocity = " << V * std::cos(M_PI * xi / L) << ", 0\n"
          << "  end\n";
      }
    s << R"(end
subsection Time integration
  set Integrator = )"
      << integrator << R"(
  set End time = 0.2412
end
subsection Implicit solver
  set Characteristic velocity = 0.01
  set Maximum time step factor = 5
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
)" << output_section(name);
    return s.str();
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit   log(argc, argv);
  const double E_prime = 1e6 / (1 - 0.3 * 0.3);
  const double T       = 2 * L / std::sqrt(E_prime / 1000);
  deallog << "period T = " << T << " s" << std::endl;
  for (const std::string integrator : {"explicit", "implicit"})
    {
      const std::string name = "bonded_bar_01_" + integrator;
      write_file(name + ".prm", scene(name, integrator));
      gmpm::parameters::RunParameters<dim> prm;
      prm.read(name + ".prm");
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const double E0         = simulator.energy_balance().total();
      double       max_energy = 0, last_kinetic = E0, first_minimum = -1;
      double       previous_time = 0;
      bool         falling       = true;
      while (simulator.advance())
        {
          const gmpm::EnergyBalance<dim> e = simulator.energy_balance();
          max_energy                       = std::max(max_energy, e.total());
          if (first_minimum < 0 && e.particle_kinetic > last_kinetic && falling)
            first_minimum = previous_time;
          falling       = e.particle_kinetic <= last_kinetic;
          last_kinetic  = e.particle_kinetic;
          previous_time = simulator.current_time();
        }
      const double          E1 = simulator.energy_balance().total();
      const StatisticsTable statistics(name + "/statistics.csv");
      deallog << integrator << ":" << std::endl;
      deallog << "  rows read: " << check(statistics.size() > 50) << std::endl;
      deallog << "  max E / E0 = " << max_energy / E0
              << ", at most 1.01: " << check(max_energy <= 1.01 * E0)
              << std::endl;
      deallog << "  first kinetic minimum / (T / 4) = "
              << first_minimum / (T / 4) << ", within 5 % of 1: "
              << check(std::abs(first_minimum / (T / 4) - 1) < 0.05)
              << std::endl;
      deallog << "  E(4 T) / E0 = " << E1 / E0 << std::endl;
      deallog << "  bonded pairs at the end: "
              << statistics.back("bonded_pairs") << std::endl;
    }
}
