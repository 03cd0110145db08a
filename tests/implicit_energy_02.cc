// With theta = 1 the implicit scheme is dissipative, Eq. (85): the total
// energy of the elastic grain rebounding between frictionless walls
// (Section 8.3, dt = 2.5 dt_exp) decreases in every step, E^n <= E^n-1,
// through at least three wall impacts, and the theta term of the energy
// ledger is positive.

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
  write_implicit_rebounding_grain("implicit_energy_02.prm",
                                  "implicit_energy_02",
                                  "set End time = 2e-6",
                                  "set Theta = 1");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("implicit_energy_02.prm");
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  double       previous   = simulator.energy_balance().total();
  const double E0         = previous;
  bool         decreasing = true;
  while (simulator.advance())
    {
      const double E = simulator.energy_balance().total();
      decreasing     = decreasing && E <= previous;
      previous       = E;
    }
  simulator.finish();

  const StatisticsTable statistics("implicit_energy_02/statistics.csv");
  const unsigned int    impacts  = wall_impacts(statistics);
  const double theta_dissipation = statistics.back("theta_dissipation");
  deallog << "wall impacts: " << impacts << ", >= 3: " << check(impacts >= 3)
          << std::endl;
  deallog << "E^n <= E^n-1 in every step: " << check(decreasing) << std::endl;
  deallog << "E_end / E^0 = " << std::setprecision(4) << previous / E0
          << ", energy lost: " << check(previous < E0) << std::endl;
  deallog << "theta dissipation / E^0 = " << theta_dissipation / E0
          << ", > 0: " << check(theta_dissipation > 0) << std::endl;
}
