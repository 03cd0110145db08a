// The multilevel preconditioners on the compression column
// (prm/compressed_grains_implicit.prm: five photoelastic disks in a
// channel under a piston driven at 10 m/s, frictionless contact with
// volume weighting, theta = 1/2, 10 dt_exp), 3 us (9 steps), with
// weighted Jacobi (2 sweeps, as the scene), the paper's multilevel V-cycle
// (3 levels) and the geometric multigrid:
//
// - every run reaches the end time and converges every step to the
//   Newton tolerance;
// - the energy bound of theta = 1/2 with a driven grain: the energy does
//   not grow beyond what the ledger's terms give it (the driver's work,
//   the contact and wall corrections' work, the dissipations), i.e. the
//   energy_balance column stays below 1e-6 (relative to E_s) in every
//   step (its largest value is -5.5e-5 with weighted Jacobi, -5.9e-5
//   multilevel, -6.1e-5 geometric: the scheme loses a little);
// - each multilevel run agrees with the weighted-Jacobi run to the Newton
//   tolerance: each step converges to ||F|| / F_scale < 1e-6 with F_scale
//   = U_0 sum m_p, so the final y-momentum may differ by steps x 1e-6 x
//   U_0 sum m_p and the final energy by twice that times U_0 (measured
//   1.4e-5 and 1.8e-5 of 7.0e-5 kg m/s per m, 1.4e-4 and 1.0e-4 of
//   1.4e-3 J/m);
// - neither needs more GMRES iterations per Newton iteration than
//   weighted Jacobi (measured 3.45 multilevel, 2.45 geometric, 5.45).
// The Newton and GMRES totals are printed, so that the run on two ranks,
// where both multilevel preconditioners divide their coarse levels between
// the ranks, is compared with the one on one rank.

#include <cmath>

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

struct Run
{
  gmpm::RunSummary summary;
  bool             converged;
  double           max_energy_balance;
  double           energy;
  double           momentum;
  unsigned int     steps;
};


Run
run(const std::string &preconditioner, const std::string &name)
{
  write_file(name + ".prm",
             last_settings_only(
               shipped_scene("compressed_grains_implicit.prm") +
               R"(
subsection Time integration
  set End time = 3e-6
end
subsection Implicit solver
  set Preconditioner   = )" +
               preconditioner +
               R"(
  set Multigrid levels = 3
end
)" +
               output_section(name,
                              "  set Output interval = 0\n"
                              "  set Write grid = false\n"
                              "  set Write stress diagnostics = false\n")));
  Run r;
  r.summary = run_to_end(name + ".prm");
  const StatisticsTable statistics(name + "/statistics.csv");
  r.converged          = all_steps_converged(statistics, 1e-6);
  r.max_energy_balance = -1;
  for (unsigned int k = 1; k < statistics.size(); ++k)
    r.max_energy_balance =
      std::max(r.max_energy_balance, statistics.at(k, "energy_balance"));
  r.energy   = statistics.back("total_energy");
  r.momentum = statistics.back("momentum_y");
  r.steps    = statistics.size() - 1;
  return r;
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  // U_0 (the scene's Characteristic velocity, m/s) and sum m_p (kg/m):
  // five disks of radius 5 mm and the piston, 11.25 x 1.25 mm, at 1900
  // kg/m^3.
  const double U_0    = 10;
  const double mass   = 1900 * (5 * M_PI * 25e-6 + 11.25e-3 * 1.25e-3);
  const Run    jacobi = run("weighted Jacobi", "implicit_multigrid_04_wj");
  const double jacobi_rate =
    double(jacobi.summary.linear_iterations) / jacobi.summary.newton_iterations;
  deallog << "weighted Jacobi: Newton iterations "
          << jacobi.summary.newton_iterations << ", GMRES iterations "
          << jacobi.summary.linear_iterations << std::endl;
  for (const std::string preconditioner : {"multilevel", "geometric multigrid"})
    {
      const Run    r = run(preconditioner,
                        "implicit_multigrid_04_" + preconditioner.substr(0, 3));
      const double rate =
        double(r.summary.linear_iterations) / r.summary.newton_iterations;
      const double momentum_bound      = r.steps * 1e-6 * U_0 * mass;
      const double energy_bound        = 2 * U_0 * momentum_bound;
      const double momentum_difference = std::abs(r.momentum - jacobi.momentum);
      const double energy_difference   = std::abs(r.energy - jacobi.energy);
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << preconditioner << ": GMRES/Newton " << rate
                  << " (weighted Jacobi " << jacobi_rate
                  << "), max energy_balance " << r.max_energy_balance
                  << " (weighted Jacobi " << jacobi.max_energy_balance
                  << "), dp_y " << momentum_difference << " of "
                  << momentum_bound << ", dE " << energy_difference << " of "
                  << energy_bound << std::endl;
      deallog << preconditioner << std::endl;
      deallog << "  reached the end time, every step converged: "
              << check(std::abs(r.summary.end_time - 3e-6) < 1e-15 &&
                       r.converged && jacobi.converged)
              << std::endl;
      deallog << "  energy_balance <= 1e-6 in every step: "
              << check(r.max_energy_balance <= 1e-6 &&
                       jacobi.max_energy_balance <= 1e-6)
              << std::endl;
      deallog << "  final p_y and E as with weighted Jacobi to the Newton "
                 "tolerance: "
              << check(r.steps == jacobi.steps &&
                       momentum_difference < momentum_bound &&
                       energy_difference < energy_bound)
              << std::endl;
      deallog << "  GMRES iterations per Newton iteration at most weighted "
                 "Jacobi's: "
              << check(rate <= jacobi_rate) << std::endl;
      deallog << "  Newton iterations " << r.summary.newton_iterations
              << ", GMRES iterations " << r.summary.linear_iterations
              << std::endl;
    }
}
