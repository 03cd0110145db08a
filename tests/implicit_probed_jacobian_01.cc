// Implicit solver/Krylov operator = probed Jacobian on a settling block (1 m
// elastic block on a frictional floor under gravity, 40 x 40 cells of the
// block, theta = 1/2, dt = 25 dt_exp, geometric multigrid probed every 100
// steps or after a step above 3 GMRES iterations per Newton iteration, to
// t = 0.05 s): GMRES multiplies by the Jacobian the multigrid was built on
// instead of the finite difference (101) of the Newton residual.
// Checked:
// - every run converges every step (||F|| / F_scale < 1e-6) without
//   halving;
// - the end state (the block's momentum, kinetic and strain energy) of
//   each run differs from that of a matrix-free run to a tolerance of
//   1e-9 by less than 1e-4 of its value (measured: matrix-free 1.9e-5,
//   probed Jacobian 3.6e-5): the probed operator converges to the same
//   solution as the matrix-free one, to the Newton tolerance;
// - the probed Jacobian needs fewer residual evaluations: below 0.75 of
//   the matrix-free run's (measured 0.73, 18 of every build's evaluations
//   are the probing), at more Newton iterations (the matrix is as old as
//   the preconditioner, so Newton converges linearly);
// - with Probed Jacobian contraction = 1e-4, below what a matrix older
//   than one step achieves, solves go on matrix-free (fallbacks > 0), each
//   fallback makes the next step probe again (more builds than with the
//   default 0.5), and the end state again agrees with the reference
//   (measured 5.5e-5).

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
    write_file(name + ".prm", last_settings_only(R"(
set Dimension = 2
subsection Geometry
  set Upper corner    = 1.2, 1.1
  set Number of cells = 48, 44
end
)" + elastic_material("block", "10e6") + R"(
subsection Grains
  set Points per cell = 2
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0.1, 0
    set Upper corner = 1.1, 1
    set Material     = block
  end
end
subsection Time integration
  set Integrator        = implicit
  set End time          = 0.05
  set Time step control = CFL
  set CFL number        = 0.25
  set Gravity           = 0, -10
end
subsection Implicit solver
  set Characteristic velocity          = 0.1
  set Preconditioner                   = geometric multigrid
  set Maximum Newton iterations        = 10
  set Maximum linear iterations        = 10
  set Maximum time step factor         = 25
  set Preconditioner rebuild interval  = 100
  set Preconditioner rebuild threshold = 3
)" + solver + R"(
end
subsection Boundary
  set Bottom                    = wall
  set Wall friction coefficient = 10
end
)" + output_section(name, "  set Output interval = 0\n")));
    Run r;
    r.summary       = run_to_end(name + ".prm");
    r.end           = end_state(name, "momentum_y", 1e-6);
    r.end.converged = r.end.converged && r.summary.halvings == 0 &&
                      std::abs(r.summary.end_time - 0.05) < 1e-12;
    return r;
  }

  /** Whether the end state of @p a is that of @p reference to 1e-4. */
  bool
  agrees(const Run &a, const Run &reference)
  {
    return end_state_difference(a.end, reference.end) < 1e-4;
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  const Run  reference =
    run("implicit_probed_jacobian_01_reference", "  set Tolerance = 1e-9\n");
  const Run matrix_free = run("implicit_probed_jacobian_01_matrix_free", "");
  const Run probed      = run("implicit_probed_jacobian_01_probed",
                         "  set Krylov operator = probed Jacobian\n");
  const Run strict      = run("implicit_probed_jacobian_01_strict",
                         "  set Krylov operator = probed Jacobian\n"
                              "  set Probed Jacobian contraction = 1e-4\n");
  for (const auto &[title, r] :
       {std::pair<std::string, Run>{"reference (tolerance 1e-9)", reference},
        std::pair<std::string, Run>{"matrix-free", matrix_free},
        std::pair<std::string, Run>{"probed Jacobian", probed},
        std::pair<std::string, Run>{"probed, contraction 1e-4", strict}})
    deallog << title << ": " << r.end.steps
            << " steps, converged without halving " << check(r.end.converged)
            << "; Newton " << r.summary.newton_iterations << ", GMRES "
            << r.summary.linear_iterations << ", evaluations "
            << r.summary.residual_evaluations << ", builds "
            << r.summary.preconditioner_builds << ", fallbacks "
            << r.summary.matrix_free_fallbacks << ", end state as the "
            << "reference's " << check(agrees(r, reference)) << std::endl;
  const double ratio = double(probed.summary.residual_evaluations) /
                       matrix_free.summary.residual_evaluations;
  deallog << std::setprecision(2) << "probed: evaluations ratio " << ratio
          << " < 0.75 " << check(ratio < 0.75) << std::endl;
  deallog << "contraction 1e-4: falls back "
          << check(strict.summary.matrix_free_fallbacks > 0)
          << ", probes more often "
          << check(strict.summary.preconditioner_builds >
                   probed.summary.preconditioner_builds)
          << std::endl;
}
