// The multilevel preconditioners in whole implicit runs: the rebounding
// grain on 32 x 32 cells (theta = 1/2, dt = 2.5 dt_exp, frictionless
// walls, to 0.5 us: one wall impact; about 3000 unknowns, so the geometric
// multigrid has a coarse level) with weighted Jacobi, the paper's
// multilevel V-cycle (2 levels, its best on this grain), algebraic and
// geometric multigrid:
//
// - every run keeps the energy bound of theta = 1/2, E^n <= E^0 (1 + 1e-6)
//   in every step, and converges every step to the Newton tolerance;
// - the multigrid runs agree with the weighted Jacobi run to the Newton
//   tolerance: final energy and x-momentum within (steps x 1e-6) of E^0
//   and of the initial |momentum|, since each step converges to ||F|| /
//   F_scale < 1e-6 (measured 1.5e-4 to 4.2e-4 against 6.2e-4);
// - no multilevel preconditioner needs more Krylov iterations per Newton
//   iteration than weighted Jacobi (measured 2.56 geometric and 2.75
//   multilevel, from the printed totals); the totals of the
//   geometric multigrid and the multilevel V-cycle are printed, since
//   their V-cycles do not depend on the partition up to the order of sums
//   over the ranks (the same on 1 and 2 ranks, where both divide their
//   coarse levels between the ranks).

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

struct Run
{
  gmpm::RunSummary summary;
  bool             bounded;
  bool             converged;
  double           energy;
  double           momentum;
  double           initial_momentum;
};


Run
run(const std::string &preconditioner, const std::string &name)
{
  constexpr int dim = 2;
  write_rebounding_grain(name + ".prm",
                         name,
                         "  set Integrator = implicit\n"
                         "  set End time = 0.5e-6\n",
                         "subsection Implicit solver\n"
                         "  set Characteristic velocity = 100\n"
                         "  set Maximum linear iterations = 10\n"
                         "  set Preconditioner = " +
                           preconditioner +
                           (preconditioner == "multilevel" ?
                              "\n  set Multigrid levels = 2" :
                              "") +
                           "\nend\n",
                         "",
                         "32");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read(name + ".prm");
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  const double E0 = simulator.energy_balance().total();
  Run          r;
  r.bounded = true;
  while (simulator.advance())
    r.bounded =
      r.bounded && simulator.energy_balance().total() <= E0 * (1 + 1e-6);
  r.summary = simulator.finish();

  const StatisticsTable statistics(name + "/statistics.csv");
  r.converged        = all_steps_converged(statistics, 1e-6);
  r.energy           = statistics.back("total_energy") / E0;
  r.initial_momentum = std::abs(statistics.at(0, "momentum_x"));
  r.momentum         = statistics.back("momentum_x") / r.initial_momentum;
  return r;
}


int
main(int argc, char **argv)
{
  MPILogInit   log(argc, argv);
  const Run    jacobi = run("weighted Jacobi", "implicit_multigrid_01_wj");
  const double jacobi_rate =
    double(jacobi.summary.linear_iterations) / jacobi.summary.newton_iterations;
  for (const std::string preconditioner :
       {"multilevel", "algebraic multigrid", "geometric multigrid"})
    {
      const Run    r = run(preconditioner,
                        "implicit_multigrid_01_" + preconditioner.substr(0, 3));
      const double rate =
        double(r.summary.linear_iterations) / r.summary.newton_iterations;
      const double energy_difference   = std::abs(r.energy - jacobi.energy);
      const double momentum_difference = std::abs(r.momentum - jacobi.momentum);
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cerr << preconditioner << ": Krylov/Newton " << rate
                  << " (weighted Jacobi " << jacobi_rate << "), dE "
                  << energy_difference << ", dp " << momentum_difference
                  << std::endl;
      deallog << preconditioner << std::endl;
      deallog << "  reached the end time: "
              << check(std::abs(r.summary.end_time - 0.5e-6) < 1e-15)
              << std::endl;
      deallog << "  E^n <= E^0 (1 + 1e-6) in every step: "
              << check(r.bounded && jacobi.bounded) << std::endl;
      deallog << "  every step converged: "
              << check(r.converged && jacobi.converged) << std::endl;
      // Each step converged to ||F|| / F_scale < 1e-6, F_scale = U_0 sum
      // m_p = |p_x^0|: the runs may drift apart by that much per step.
      const double bound = 1e-6 * r.summary.n_steps;
      deallog << "  final E and p_x as with weighted Jacobi to steps x 1e-6: "
              << check(energy_difference < bound && momentum_difference < bound)
              << std::endl;
      deallog << "  Krylov iterations per Newton iteration at most weighted "
                 "Jacobi's: "
              << check(rate <= jacobi_rate) << std::endl;
      if (preconditioner != "algebraic multigrid")
        deallog << "  Newton iterations " << r.summary.newton_iterations
                << ", Krylov iterations " << r.summary.linear_iterations
                << std::endl;
    }
}
