// Implicit Solver/Preconditioner rebuild threshold on the rebounding grain
// (Section 8.3, dt = 2.5 dt_exp, weighted Jacobi, through the first wall
// impact to t = 0.5 us) with a rebuild interval longer than the run: the
// diagonal is then probed again only when dt changes by more than 10 %
// or, with the threshold, in the step after one whose GMRES iterations per
// Newton iteration exceeded it. Checked: every step after one above the
// threshold probes; the threshold adds builds to the run without it, but
// fewer than one per step; every step converges.

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  struct Run
  {
    unsigned int steps = 0, builds = 0, above = 0, above_then_probed = 0;
    double       linear_per_newton = 0;
    bool         consecutive = true, converged = false;
  };

  Run
  run(const std::string &name, const double threshold)
  {
    write_implicit_rebounding_grain(
      name + ".prm",
      name,
      "set End time = 5e-7",
      "set Preconditioner rebuild interval = 100000\n"
      "  set Preconditioner rebuild threshold = " +
        std::to_string(threshold));
    const gmpm::RunSummary summary = run_to_end(name + ".prm");
    const StatisticsTable  statistics(name + "/statistics.csv");
    Run                    result;
    result.converged = all_steps_converged(statistics, 1e-6);
    result.steps     = statistics.size() - 1;
    result.linear_per_newton =
      double(summary.linear_iterations) / summary.newton_iterations;
    for (unsigned int r = 1; r < statistics.size(); ++r)
      {
        result.builds += statistics.at(r, "preconditioner_builds");
        if (r + 1 < statistics.size())
          {
            result.consecutive =
              result.consecutive &&
              statistics.at(r + 1, "step") == statistics.at(r, "step") + 1;
            const double linear = statistics.at(r, "linear_iterations");
            const double newton = statistics.at(r, "newton_iterations");
            if (threshold > 0 && linear > threshold * newton)
              {
                ++result.above;
                if (statistics.at(r + 1, "preconditioner_builds") > 0)
                  ++result.above_then_probed;
              }
          }
      }
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit   log(argc, argv);
  const double threshold = 3;
  const Run    interval  = run("implicit_rebuild_01_interval", 0);
  const Run    adaptive  = run("implicit_rebuild_01_threshold", threshold);
  for (const auto &[title, r] :
       {std::pair<std::string, Run>{"interval alone", interval},
        std::pair<std::string, Run>{"threshold 3", adaptive}})
    deallog << title << ": " << r.steps << " steps, " << r.builds
            << " builds, GMRES/Newton " << std::setprecision(4)
            << r.linear_per_newton << ", converged " << check(r.converged)
            << ", one row per step " << check(r.consecutive) << std::endl;
  deallog << "steps above the threshold: " << adaptive.above
          << ", probed in the next step: " << adaptive.above_then_probed << " "
          << check(adaptive.above > 0 &&
                   adaptive.above_then_probed == adaptive.above)
          << std::endl;
  deallog << "threshold adds builds "
          << check(adaptive.builds > interval.builds)
          << ", fewer than one per step "
          << check(adaptive.builds < adaptive.steps) << std::endl;
}
