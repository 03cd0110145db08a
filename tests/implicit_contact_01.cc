// Two elastic balls in a head-on collision in 3D, implicit theta = 1/2 with
// weighted Jacobi (81 probing colours in 3D) and frictionless, volume
// weighted contact: the total momentum stays zero up to the Newton
// tolerance, |p| < tol F_scale = 2e-6 of one ball's initial momentum in
// every step (internal forces sum to zero and the contact correction of
// Eq. (11) only exchanges momentum, so a step's momentum error is the sum
// of the residual entries, Eq. (96)); the energy never exceeds
// E^0 (1 + 1e-6); and the balls rebound: each one's x-momentum changes
// sign.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  constexpr int dim = 3;
  write_file("implicit_contact_01.prm", R"(
set Dimension = 3
subsection Geometry
  set Upper corner = 1, 1, 1
  set Number of cells = 10, 10, 10
end
subsection Materials
  subsection Material 1
    set Name = soft
    set Density = 1000
    set Bulk modulus = 1e6
    set Shear modulus = 5e5
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.5, 0.5
    set Radius = 0.19
    set Material = soft
    set Velocity = 5, 0, 0
  end
  subsection Grain 2
    set Center = 0.7, 0.5, 0.5
    set Radius = 0.19
    set Material = soft
    set Velocity = -5, 0, 0
  end
end
subsection Time integration
  set Integrator = implicit
  set End time = 0.05
end
subsection Implicit solver
  set Characteristic velocity = 5
  set Preconditioner = weighted Jacobi
end
subsection Output
  set Directory = implicit_contact_01
  set Progress interval = 0
end
)");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("implicit_contact_01.prm");
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  const double p_ball = std::abs(
    gmpm::measure_grain_motion(simulator.material_points(), 2)[0].momentum[0]);
  const double E0    = simulator.energy_balance().total();
  double       max_p = 0, max_E = 0;
  while (simulator.advance())
    {
      const gmpm::EnergyBalance<dim> e = simulator.energy_balance();
      max_p                            = std::max(max_p, e.momentum.norm());
      max_E                            = std::max(max_E, e.total() / E0);
    }
  const auto end = gmpm::measure_grain_motion(simulator.material_points(), 2);
  std::cerr << "max |p| / p_ball = " << max_p / p_ball
            << ", max E/E0 = " << max_E << std::endl;
  deallog << "|total momentum| < tol F_scale every step: "
          << check(max_p < 1e-6 * 2 * p_ball) << std::endl;
  deallog << "E^n <= E^0 (1 + 1e-6): " << check(max_E <= 1 + 1e-6) << std::endl;
  const double E_end = simulator.energy_balance().total();
  deallog << "E_end / E^0 = " << std::setprecision(3) << E_end / E0
          << std::endl;
  deallog << "x-momentum at the end / at the start, balls 1 and 2: "
          << end[0].momentum[0] / p_ball << ", " << -end[1].momentum[0] / p_ball
          << std::endl;
  deallog << "balls rebound: "
          << check(end[0].momentum[0] < 0 && end[1].momentum[0] > 0)
          << std::endl;
}
