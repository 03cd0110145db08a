// The implicit shear cell (prm/shear_cell_implicit.prm: 80 von Mises HMX
// disks sheared between attached walls, theta = 1/2, dt <= 10 dt_exp, at
// most 10 Newton and 20 GMRES iterations with the polynomial line search,
// the incomplete LU of the Jacobian composed by iterate, volume weighting
// relaxed over tau_V = 0.25 dx / c) over its first 0.3 us, while the
// grains begin to yield at their contacts (issue 13). With Table VII's 5
// Newton and 5 GMRES iterations, full steps and weighted Jacobi, Newton
// fails from t = 0.119 us on and dt is halved 20 times by 0.3 us; with
// the scene's settings not once (measured: 52 steps, 2.14 Newton
// iterations per step, 6.8 GMRES iterations per Newton iteration; 5.6
// with the exact LU).
// Checked: the end is reached with every step converged (||F|| / F_scale
// < 1e-6) and no halving, the grains have yielded (plastic dissipation >
// 0) and the energy ledger of Eq. (85) closes to 2e-3 (measured 8.2e-4).

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit        log(argc, argv);
  const std::string name = "shear_cell_implicit_01";
  write_file(
    name + ".prm",
    last_settings_only(
      shipped_scene("shear_cell_implicit.prm") + R"(
subsection Time integration
  set End time = 3e-7
end
)" +
      output_section(name,
                     "  set Output interval = 0\n  set Write grid = false\n"
                     "  set Write stress diagnostics = false\n")));
  const gmpm::RunSummary summary = run_to_end(name + ".prm");
  const StatisticsTable  statistics(name + "/statistics.csv");
  const double           plastic = statistics.back("plastic_dissipation");
  const double           balance = statistics.back("energy_balance");
  deallog << statistics.size() - 1 << " steps to t = " << summary.end_time
          << ": end reached "
          << check(std::abs(summary.end_time - 3e-7) < 1e-18) << ", converged "
          << check(all_steps_converged(statistics, 1e-6)) << ", halvings "
          << summary.halvings << " " << check(summary.halvings == 0)
          << std::endl;
  deallog << "Newton per step " << std::setprecision(4)
          << double(summary.newton_iterations) / (statistics.size() - 1)
          << ", GMRES/Newton "
          << double(summary.linear_iterations) / summary.newton_iterations
          << std::endl;
  deallog << "plastic dissipation " << plastic << " J/m, grains yield "
          << check(plastic > 0) << "; energy balance " << balance
          << ", closes to 2e-3 " << check(std::abs(balance) < 2e-3)
          << std::endl;
}
