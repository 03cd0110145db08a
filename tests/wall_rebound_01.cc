// The rebounding grain of Table II hits the left wall once: its x-momentum
// changes sign, no point gets closer to the wall than -dx/2 (none enters
// the wall by more than half a cell, none is lost), and the total energy
// stays within a stated bound. The explicit scheme is known to gain energy
// at impacts (Section 8.3, Fig. 6); the gain falls linearly with alpha. With
// the constrained stress velocity (the default) it is below 0.9 E0 at
// alpha = 0.25 (measured 0.81) and 0.4 E0 at alpha = 0.1 (0.35); with the
// stress velocity 'transferred' (Eq. (46) read literally, which lets a box
// resting on a floor jump) it is below 0.5 E0 at alpha = 0.25 (0.37). With
// 'Wall contact detection = gap' (the wall corrects only nodes whose
// material lies within half a cell of it) the gain is a tenth: below
// 0.1 E0 at alpha = 0.25 (0.088) and 0.05 E0 at alpha = 0.1 (0.040).

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  constexpr int dim = 2;
  struct Case
  {
    std::string stress_velocity;
    double      alpha, bound;
    std::string detection;
  };
  for (const Case &c : {Case{"constrained", 0.25, 0.9, "shared node"},
                        Case{"constrained", 0.1, 0.4, "shared node"},
                        Case{"transferred", 0.25, 0.5, "shared node"},
                        Case{"constrained", 0.25, 0.1, "gap"},
                        Case{"constrained", 0.1, 0.05, "gap"}})
    {
      write_rebounding_grain(
        "wall_rebound_01.prm",
        "wall_rebound_01",
        "  set End time = 6e-7\n  set CFL number = " + std::to_string(c.alpha) +
          "\n  set Explicit stress velocity = " + c.stress_velocity,
        "subsection Boundary\n  set Wall contact detection = " + c.detection +
          "\nend\n");
      gmpm::parameters::RunParameters<dim> prm;
      prm.read("wall_rebound_01.prm");
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const gmpm::EnergyBalance<dim> e0 = simulator.energy_balance();

      const double h         = prm.geometry.cell_size()[0];
      double       min_x     = 1e300;
      double       max_drift = 0;
      do
        {
          for (const auto &p : simulator.material_points().handler())
            min_x = std::min(min_x, p.get_location()[0]);
          const gmpm::EnergyBalance<dim> e = simulator.energy_balance();
          max_drift =
            std::max(max_drift, std::abs(e.total() - e0.total()) / e0.total());
      } while (simulator.advance());
      min_x = Utilities::MPI::min(min_x, MPI_COMM_WORLD);
      const gmpm::EnergyBalance<dim> e1 = simulator.energy_balance();

      deallog << c.stress_velocity << ", alpha = " << c.alpha
              << ", wall contact detection " << c.detection << ":" << std::endl;
      deallog << "  initial x-momentum < 0: " << check(e0.momentum[0] < 0)
              << std::endl;
      deallog << "  final x-momentum > 0: " << check(e1.momentum[0] > 0)
              << std::endl;
      deallog << "  final / initial |x-momentum| = "
              << std::abs(e1.momentum[0] / e0.momentum[0]) << std::endl;
      deallog << "  no point beyond half a cell into the wall: "
              << check(min_x > -0.5 * h) << std::endl;
      deallog << "  no point lost: " << check(e1.n_points == e0.n_points)
              << std::endl;
      deallog << "  max |E - E0|/E0 = " << max_drift << ", below " << c.bound
              << ": " << check(max_drift < c.bound) << std::endl;
    }
}
