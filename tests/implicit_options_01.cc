// Options of the implicit solver on the rebounding grain (Section 8.3,
// dt = 2.5 dt_exp, through the first wall impact to t = 0.5 us): the
// Eisenstat-Walker forcing term, a Jacobi diagonal reused over 5 steps,
// one Jacobi sweep, theta = 0.75, and the backtracking and polynomial line
// searches (which must not cost more Newton iterations than full steps on
// this smooth problem, where the full step is accepted). Each run completes
// with every step converged (||F|| / F_scale < 1e-6), keeps E^n <= E^0 (1 +
// 1e-6), and its energy ledger closes: |E + dissipated - E^0| / E^0 < 0.01 at
// the end.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit                                             log(argc, argv);
  const std::vector<std::pair<std::string, std::string>> options = {
    {"full steps", "set Line search = full step"},
    {"Eisenstat-Walker", "set Forcing term method = Eisenstat-Walker"},
    {"diagonal reused over 5 steps", "set Preconditioner rebuild interval = 5"},
    {"one Jacobi sweep", "set Jacobi sweeps = 1"},
    {"theta = 0.75", "set Theta = 0.75"},
    {"backtracking line search", "set Line search = backtrack"},
    {"polynomial line search", "set Line search = polynomial"}};
  unsigned int n                    = 0;
  unsigned int full_step_iterations = 0;
  for (const auto &[title, entry] : options)
    {
      const std::string name = "implicit_options_01_" + std::to_string(n++);
      write_implicit_rebounding_grain(name + ".prm",
                                      name,
                                      "set End time = 5e-7",
                                      entry);
      gmpm::parameters::RunParameters<2> prm;
      prm.read(name + ".prm");
      gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const double E0      = simulator.energy_balance().total();
      bool         bounded = true;
      while (simulator.advance())
        bounded =
          bounded && simulator.energy_balance().total() <= E0 * (1 + 1e-6);
      const gmpm::RunSummary summary = simulator.finish();
      const StatisticsTable  statistics(name + "/statistics.csv");
      const bool             converged = all_steps_converged(statistics, 1e-6);
      const double           balance   = statistics.back("energy_balance");
      deallog << title << ": end reached "
              << check(std::abs(summary.end_time - 5e-7) < 1e-18)
              << ", converged " << check(converged) << ", E bounded "
              << check(bounded) << ", ledger closes "
              << check(std::abs(balance) < 0.01) << std::endl;
      deallog << title << ": E_end / E^0 = " << std::setprecision(4)
              << statistics.back("total_energy") / E0 << ", GMRES/Newton "
              << double(summary.linear_iterations) / summary.newton_iterations
              << std::endl;
      if (entry == "set Line search = full step")
        full_step_iterations = summary.newton_iterations;
      else if (entry.find("Line search") != std::string::npos)
        deallog << title << ": Newton iterations " << summary.newton_iterations
                << " (full steps " << full_step_iterations << "), not more "
                << check(full_step_iterations > 0 &&
                         summary.newton_iterations <= full_step_iterations)
                << std::endl;
    }
}
