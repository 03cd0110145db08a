// The energy the implicit theta = 1/2 scheme loses in the rebounding grain
// (Section 8.3, dt = 2.5 dt_exp, weighted Jacobi, at most 10 GMRES
// iterations) to t = 0.5 us, through one impact on the left wall, with the
// paper's linear shape functions and with uGIMP (Geometry/Shape functions),
// on 32^2 and 64^2 cells (17 and 34 cells across the grain). Nearly all of
// it is the lumped-mass term (84): velocity increments that vary within a
// point's support, dropped in the transfer back to the points. With linear
// functions a stressed point that crosses a cell face moves its force to
// other nodes in a jump, and the loss grows as the grid is refined
// (measured 6.85 % and 7.93 % of E^0); with uGIMP the force moves smoothly
// and the loss falls with the cell size (2.65 % and 1.65 %). Checked: the
// linear loss grows, the uGIMP loss falls by more than a factor 1.4 and is
// below 2 % of E^0 at 64^2, a third of the linear one; the ledger accounts
// for the loss to 0.3 % of E^0 at the end.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  struct Loss
  {
    double       end, unaccounted;
    unsigned int impacts;
  };

  Loss
  run(const std::string &shapes, const unsigned int cells)
  {
    const std::string name =
      "gimp_energy_01_" + shapes + "_" + std::to_string(cells);
    write_rebounding_grain(name + ".prm",
                           name,
                           "  set Integrator = implicit\n  set End time = 5e-7",
                           "subsection Implicit solver\n"
                           "  set Characteristic velocity = 100\n"
                           "  set Preconditioner = weighted Jacobi\n"
                           "  set Maximum linear iterations = 10\n"
                           "end\n"
                           "subsection Geometry\n"
                           "  set Shape functions = " +
                             shapes + "\nend",
                           "",
                           std::to_string(cells));
    gmpm::parameters::RunParameters<2> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.run();
    const StatisticsTable statistics(name + "/statistics.csv");
    const double          E0 = statistics.at(0, "total_energy");
    return {1 - statistics.back("total_energy") / E0,
            statistics.back("energy_balance"),
            wall_impacts(statistics)};
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  Loss       loss[2][2];
  for (unsigned int s = 0; s < 2; ++s)
    for (unsigned int r = 0; r < 2; ++r)
      {
        const std::string  shapes = s == 0 ? "linear" : "uGIMP";
        const unsigned int cells  = r == 0 ? 32 : 64;
        loss[s][r]                = run(shapes, cells);
        deallog << shapes << ", " << cells
                << "^2 cells: " << std::setprecision(3)
                << "(E^0 - E) / E^0 = " << loss[s][r].end
                << ", wall impacts >= 1: " << check(loss[s][r].impacts >= 1)
                << ", unaccounted " << loss[s][r].unaccounted
                << ", below 0.003: "
                << check(std::abs(loss[s][r].unaccounted) < 0.003)
                << std::setprecision(6) << std::endl;
      }
  deallog << "linear: the loss grows as the grid is refined: "
          << check(loss[0][1].end > loss[0][0].end) << std::endl;
  deallog << "uGIMP: the loss falls by more than 1.4: "
          << check(loss[1][0].end > 1.4 * loss[1][1].end) << std::endl;
  deallog << "uGIMP at 64^2: below 0.02 and a third of linear: "
          << check(loss[1][1].end < 0.02 && loss[1][1].end < loss[0][1].end / 3)
          << std::endl;
}
