// Implicit solver/Preconditioner on footprint change = carry over on the
// rebounding grain (Section 8.3, HMX disk at -100 m/s on 32 x 32 cells,
// dt = 2.5 dt_exp, through the first wall impact to t = 0.5 us), with the
// preconditioner probed every 100 steps or after a step above 8 GMRES
// iterations per Newton iteration. The moving disk changes its footprint
// every few steps; with carry over the preconditioner of the build is
// applied to the unknowns that remain and a new unknown is scaled by its
// lumped mass, instead of probing again.
// Checked:
// - every run converges every step (||F|| / F_scale < 1e-8) to the end
//   time, without halving for incomplete LU and the geometric multigrid
//   (weighted Jacobi carried over halves dt once, in the impact);
// - the end state (the grain's momentum, kinetic and strain energy) of a
//   run without halving agrees with that of a run to a tolerance of 1e-10
//   (incomplete LU, rebuilt on every footprint change) to 1e-5 of its
//   value (measured up to 7.1e-6; at the default tolerance 1e-6 the
//   strain energy of the vibrating grain differs by 2 %), since only the
//   preconditioner changes;
// - carry over probes incomplete LU less often than rebuilding on every
//   footprint change (fewer than half the builds) and needs fewer residual
//   evaluations.

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  struct Run
  {
    gmpm::RunSummary summary;
    EndState         end;
  };

  Run
  run(const std::string &name, const std::string &solver)
  {
    write_rebounding_grain(
      name + ".prm",
      name,
      "  set Integrator = implicit\n"
      "  set End time = 5e-7\n",
      "subsection Implicit solver\n" +
        merged_entries("  set Characteristic velocity = 100\n"
                       "  set Maximum linear iterations = 10\n"
                       "  set Tolerance = 1e-8\n"
                       "  set Preconditioner rebuild interval = 100\n"
                       "  set Preconditioner rebuild threshold = 8\n",
                       solver) +
        "\nend\n",
      "",
      "32");
    Run r;
    r.summary = run_to_end(name + ".prm");
    r.end     = end_state(name, "momentum_x", 1e-8);
    r.end.converged =
      r.end.converged && std::abs(r.summary.end_time - 5e-7) < 1e-18;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit        log(argc, argv);
  const std::string ilu = "  set Preconditioner = incomplete LU\n";
  const std::string carry_over =
    "  set Preconditioner on footprint change = carry over\n";
  const Run reference =
    run("implicit_carry_over_01_reference", ilu + "  set Tolerance = 1e-10\n");
  const Run rebuild     = run("implicit_carry_over_01_rebuild", ilu);
  const Run ilu_carried = run("implicit_carry_over_01_ilu", ilu + carry_over);
  const Run multigrid_carried =
    run("implicit_carry_over_01_multigrid",
        "  set Preconditioner = geometric multigrid\n" + carry_over);
  const Run jacobi_carried =
    run("implicit_carry_over_01_jacobi",
        "  set Preconditioner = weighted Jacobi\n" + carry_over);
  for (const auto &[title, r, halving_allowed] :
       {std::tuple<std::string, Run, bool>{"reference (incomplete LU, "
                                           "tolerance 1e-10)",
                                           reference,
                                           false},
        std::tuple<std::string, Run, bool>{"incomplete LU, rebuild",
                                           rebuild,
                                           false},
        std::tuple<std::string, Run, bool>{"incomplete LU, carry over",
                                           ilu_carried,
                                           false},
        std::tuple<std::string, Run, bool>{"geometric multigrid, carry over",
                                           multigrid_carried,
                                           false},
        std::tuple<std::string, Run, bool>{"weighted Jacobi, carry over",
                                           jacobi_carried,
                                           true}})
    {
      deallog << title << ": " << r.end.steps << " steps, converged "
              << check(r.end.converged &&
                       (halving_allowed || r.summary.halvings == 0))
              << "; Newton " << r.summary.newton_iterations << ", GMRES "
              << r.summary.linear_iterations << ", evaluations "
              << r.summary.residual_evaluations << ", builds "
              << r.summary.preconditioner_builds << ", halvings "
              << r.summary.halvings;
      // A halving changes the steps, so the end state is that of another
      // discretization.
      if (!halving_allowed)
        {
          const double d = end_state_difference(r.end, reference.end);
          deallog << std::setprecision(2)
                  << "; end state differs from the reference's by " << d
                  << " < 1e-5 " << check(d < 1e-5) << std::setprecision(6);
        }
      deallog << std::endl;
    }
  const double builds = double(ilu_carried.summary.preconditioner_builds) /
                        rebuild.summary.preconditioner_builds;
  const double evaluations = double(ilu_carried.summary.residual_evaluations) /
                             rebuild.summary.residual_evaluations;
  deallog << std::setprecision(2)
          << "incomplete LU carried over / rebuilt: builds " << builds
          << " < 0.5 " << check(builds < 0.5) << ", residual evaluations "
          << evaluations << " < 1 " << check(evaluations < 1) << std::endl;
}
