// The energy bound of the theta scheme, E^n <= E^0 + W^n (Eqs. (89)-(90)),
// on the implicit rebounding grain (Table III with weighted Jacobi, theta =
// 1/2), issue 14 item 7. At 100 m/s (points compressed by a few per cent)
// the bound holds through a wall impact. At 3000 m/s (0.9 of the wave
// speed) the points are compressed to a few per cent of their volume; the
// linear small-strain material, whose force V_p sigma : grad s has no
// potential when V_p changes, then gains energy (before: E / E^0 = 1.256
// at 45 ns with no word), and the run stops at the first statistics row
// that exceeds the bound by more than 'Energy bound tolerance', naming the
// step and the range of V / V^0.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  const std::string implicit_solver = R"(
subsection Implicit solver
  set Characteristic velocity = 100
  set Preconditioner = weighted Jacobi
  set Maximum time step factor = 2.5
end
)";
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);

  write_rebounding_grain("energy_bound_01_slow.prm",
                         "energy_bound_01_slow",
                         "  set Integrator = implicit\n  set End time = 6e-7\n",
                         implicit_solver);
  gmpm::parameters::RunParameters<2> slow;
  slow.read("energy_bound_01_slow.prm");
  {
    gmpm::Simulator<2> simulator(slow, MPI_COMM_WORLD);
    simulator.run();
  }
  const StatisticsTable table("energy_bound_01_slow/statistics.csv");
  double                max_excess = -1, max_wall_nodes = 0;
  for (unsigned int i = 0; i < table.size(); ++i)
    {
      const double work =
        table.at(i, "normal_contact_work") + table.at(i, "bond_work") +
        table.at(i, "gravity_work") + table.at(i, "driven_grain_work");
      max_excess     = std::max(max_excess,
                            (table.at(i, "total_energy") - work -
                             table.at(0, "total_energy")) /
                              table.at(0, "total_energy"));
      max_wall_nodes = std::max(max_wall_nodes, table.at(i, "wall_nodes"));
    }
  deallog << "100 m/s: " << table.size()
          << " rows, wall impact: " << check(max_wall_nodes > 0)
          << ", max (E - W - E0) / E0 = " << max_excess
          << " <= 1e-6: " << check(max_excess <= 1e-6) << std::endl;

  write_rebounding_grain("energy_bound_01_fast.prm",
                         "energy_bound_01_fast",
                         "  set Integrator = implicit\n  set End time = 1e-7\n",
                         implicit_solver,
                         "",
                         "17",
                         "-3000, 0");
  gmpm::parameters::RunParameters<2> fast;
  fast.read("energy_bound_01_fast.prm");
  std::string message = "runs";
  try
    {
      gmpm::Simulator<2> simulator(fast, MPI_COMM_WORLD);
      simulator.run();
    }
  catch (const ExceptionBase &e)
    {
      message = exception_text(e);
    }
  deallog << "3000 m/s: " << message << std::endl;
}
