// Newton failure halves the time step (Section 8.2): the rebounding grain
// with the settings of Table III (no preconditioner, at most 5 Krylov
// vectors and 20 Newton iterations, dt_max = 2.5 dt_exp) through its first
// wall impact. Some steps do not converge at the full step; they are
// retried with dt/2 (or less) and complete; every accepted step has
// ||F|| / F_scale < 1e-6, and a halved step is no longer than
// 2.5 dt_exp / 2^halvings.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  write_implicit_rebounding_grain("implicit_halving_01.prm",
                                  "implicit_halving_01",
                                  "set End time = 2.5e-7",
                                  "set Preconditioner = none\n"
                                  "  set Maximum linear iterations = 5\n"
                                  "  set Maximum Newton iterations = 20");
  gmpm::parameters::RunParameters<2> prm;
  prm.read("implicit_halving_01.prm");
  gmpm::Simulator<2>     simulator(prm, MPI_COMM_WORLD);
  const gmpm::RunSummary summary = simulator.run();

  const double dt_exp =
    0.25 * (1.38006e-4 / 17) / std::sqrt((11.36e9 + 4. / 3 * 7.48e9) / 1900);
  const StatisticsTable statistics("implicit_halving_01/statistics.csv");
  const bool            converged      = all_steps_converged(statistics, 1e-6);
  bool                  halved_shorter = true;
  unsigned int          halvings       = 0;
  for (unsigned int r = 1; r < statistics.size(); ++r)
    {
      const double n = statistics.at(r, "dt_halvings");
      halvings += n;
      if (n > 0)
        halved_shorter = halved_shorter && statistics.at(r, "dt") <=
                                             2.5 * dt_exp / std::pow(2, n);
    }
  deallog << "reached the end time: "
          << check(std::abs(summary.end_time - 2.5e-7) < 1e-18) << std::endl;
  deallog << "dt halvings: " << summary.halvings << " in "
          << statistics.size() - 1
          << " steps, halved: " << check(summary.halvings > 0) << std::endl;
  deallog << "statistics count the same halvings: "
          << check(halvings == summary.halvings) << std::endl;
  deallog << "every step converged: " << check(converged) << std::endl;
  deallog << "halved steps are shorter: " << check(halved_shorter) << std::endl;
}
