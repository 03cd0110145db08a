// Energy stability of the implicit theta scheme, Eqs. (89)-(90): with
// theta = 1/2 the elastic grain rebounding between frictionless walls
// (Section 8.3, dt = 2.5 dt_exp) keeps E^n <= E^0 (1 + tol), tol = 1e-6,
// in every step through at least three wall impacts, and the energy
// ledger of Eq. (85) closes: |E + dissipated - E^0| / E^0 < 0.01 at the
// end (the lumped-mass decrement (84) is the only dissipation here).

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  constexpr int dim = 2;
  write_implicit_rebounding_grain("implicit_energy_01.prm",
                                  "implicit_energy_01",
                                  "set End time = 2e-6",
                                  "set Theta = 0.5");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("implicit_energy_01.prm");
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  const double E0 = simulator.energy_balance().total();

  const double tol       = 1e-6;
  bool         bounded   = true;
  double       max_ratio = 0;
  while (simulator.advance())
    {
      const double E = simulator.energy_balance().total();
      bounded        = bounded && E <= E0 * (1 + tol);
      max_ratio      = std::max(max_ratio, E / E0);
    }
  const gmpm::RunSummary summary = simulator.finish();

  const StatisticsTable statistics("implicit_energy_01/statistics.csv");
  const unsigned int    impacts = wall_impacts(statistics);
  const double          balance = statistics.back("energy_balance");
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cerr << "max E/E0 = " << max_ratio << ", impacts " << impacts
              << ", balance " << balance << std::endl;
  deallog << "reached the end time: "
          << check(std::abs(summary.end_time - 2e-6) < 1e-15) << std::endl;
  deallog << "wall impacts >= 3: " << check(impacts >= 3) << std::endl;
  deallog << "E^n <= E^0 (1 + 1e-6) in every step: " << check(bounded)
          << std::endl;
  deallog << "|E + dissipated - E^0| / E^0 < 0.01 at the end: "
          << check(std::abs(balance) < 0.01) << std::endl;
}
