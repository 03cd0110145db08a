// The geometric multigrid and the paper's multilevel V-cycle (all levels,
// coarse particles) in 3D and across periodic sides, against weighted
// Jacobi on the same steps:
//
// - 3D: an elastic block (E = 10 MPa) on a sticking floor under gravity,
//   12 x 12 x 11 cells, 6 steps of 25 dt_exp (trilinear prolongation,
//   27 x 3 probing colours; measured 3.0 GMRES iterations per Newton
//   iteration, multilevel 3.7, against 6.6), with Jacobi weight 0.55: in
//   3D at this step lambda_max(D^-1 J~) is about 3.1, so the paper's 0.67
//   diverges (weighted Jacobi then took 123 Newton iterations and 5
//   halvings for the 6 steps, 11 and none with 0.55);
// - 2D periodic: two blocks moving towards each other across a periodic
//   side, frictional contact and a frictional floor, 20 steps of
//   10 dt_exp (the coarse lattice wraps around too; contact between the
//   grains is not in the preconditioned operator (114), so GMRES needs
//   more iterations than for one grain: measured 6.4 against 9.4 for
//   weighted Jacobi).
//
// Every step converges with no halving of dt, and both multilevel
// preconditioners need fewer GMRES iterations per Newton iteration than
// weighted Jacobi (multilevel: 3.67 in 3D, 8.58 against 9.43 periodic; the
// coarse levels wrap around periodic sides). On 2 ranks, where both
// preconditioners divide their coarse levels between the ranks, the
// printed counts are the same as on one.

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

const std::string block_3d = R"(
set Dimension = 3
subsection Geometry
  set Upper corner    = 1.2, 1.2, 1.1
  set Number of cells = 12, 12, 11
end
subsection Grains
  set Points per cell  = 2
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0.1, 0.1, 0
    set Upper corner = 1.1, 1.1, 1
    set Material     = block
  end
end
subsection Time integration
  set Maximum number of steps = 6
  set Gravity = 0, 0, -10
end
subsection Implicit solver
  set Maximum time step factor = 25
  set Jacobi weight            = 0.55
end
subsection Boundary
  set Bottom = wall
  set Wall friction coefficient = 10
end
)";

template <int dim>
double
krylov_per_newton(const std::string &scene,
                  const std::string &preconditioner,
                  const std::string &name,
                  bool              &converged)
{
  write_file(name + ".prm",
             scene + elastic_material("block", "10e6") + R"(
subsection Time integration
  set Integrator        = implicit
  set End time          = 10
end
subsection Implicit solver
  set Characteristic velocity   = 0.5
  set Maximum linear iterations = 10
  set Preconditioner            = )" +
               preconditioner + "\nend\n" + output_section(name));
  const gmpm::RunSummary summary = run_to_end<dim>(name + ".prm");
  const StatisticsTable  statistics(name + "/statistics.csv");
  converged = all_steps_converged(statistics, 1e-6) && summary.halvings == 0;
  return double(summary.linear_iterations) / summary.newton_iterations;
}


template <int dim>
void
compare(const std::string &label, const std::string &scene)
{
  bool         jacobi_converged;
  const double jacobi = krylov_per_newton<dim>(scene,
                                               "weighted Jacobi",
                                               "implicit_multigrid_02_wj",
                                               jacobi_converged);
  deallog << label << ": GMRES/Newton weighted Jacobi " << std::setprecision(3)
          << jacobi << std::endl;
  for (const std::string preconditioner : {"geometric multigrid", "multilevel"})
    {
      bool         converged;
      const double rate = krylov_per_newton<dim>(scene,
                                                 preconditioner,
                                                 "implicit_multigrid_02_" +
                                                   preconditioner.substr(0, 3),
                                                 converged);
      deallog << label << ", " << preconditioner << ": GMRES/Newton " << rate
              << std::endl;
      deallog << label << ", " << preconditioner
              << ": every step converged, no halving: " << check(converged)
              << std::endl;
      deallog << label << ", " << preconditioner
              << ": fewer GMRES iterations per Newton iteration: "
              << check(rate < jacobi) << std::endl;
    }
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  compare<3>("3D block", block_3d);
  compare<2>("2D periodic contact", periodic_blocks_scene());
}
