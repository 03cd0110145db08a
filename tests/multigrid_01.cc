// The probed Jacobian of the simplified residual and the geometric
// multigrid built on it, on an elastic block resting on a sticking wall
// under gravity, at 25 dt_exp:
//
// - the assembled Jacobian times a random vector equals the matrix-free
//   finite difference (F~(x + eps r) - F~(x)) / eps of Eq. (113) to the
//   finite-difference truncation (measured 1e-7, bound 1e-5);
// - the prolongation reproduces a bilinear field exactly (round-off), and
//   P^T A P is symmetric where A is (A replaced by (A + A^T) / 2);
// - the V-cycle as a stand-alone solver, x += V (b - A x), reduces the
//   residual by a factor below 0.2 per cycle (measured 0.17), and the
//   factor does not grow from 32^2 to 128^2 cells;
// - the incomplete LU ILU(k) of the same Jacobian: on one rank, with the
//   fill level of the block's graph bandwidth (16), it is the exact LU, A
//   ILU^-1 b = b to round-off (measured 1.4e-15); as a stand-alone solver
//   ILU(0) reduces the residual by a factor below 0.5 per iteration
//   (measured 0.44) and ILU(2) by less (0.15). On two ranks, where each
//   rank factors its own rows, every factor is below 0.65 (0.58-0.60);
// - the V-cycle smoothed by ILU(0) instead of Chebyshev (Multigrid smoother
//   = incomplete LU): factor below 0.05 on one rank (measured 0.037-0.041),
//   below 0.25 on two (0.20-0.21: each rank factors its own rows), and not
//   growing from 32^2 to 128^2 cells.
//@ label debug

#include <gmpm/integrators/theta_residual.h>
#include <gmpm/solvers/incomplete_lu.h>
#include <gmpm/solvers/multigrid.h>
#include <gmpm/solvers/probed_jacobian.h>

#include <EpetraExt_MatrixMatrix.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_Operator.h>
#include <Epetra_Vector.h>

#include "probed_operators.h"
#include "scenes.h"
#include "step_scene.h"
#include "tests.h"

using gmpm::solvers::NonlinearSystem;
constexpr int dim = 2;

/** The block on an n x n grid, its residual at the predictor x. */
struct Block
{
  explicit Block(const unsigned int n)
  {
    const std::string name = "multigrid_01_" + std::to_string(n) + ".prm";
    write_file(name,
               R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = )" +
                 std::to_string(n) + ", " + std::to_string(n) + R"(
end
)" + elastic_material("block", "10e6") +
                 R"(
subsection Grains
  set Number of grains = 1
  set Points per cell = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.125, 0
    set Upper corner = 0.875, 0.75
    set Material = block
  end
end
subsection Time integration
  set Gravity = 0, -10
end
subsection Boundary
  set Bottom = wall
  set Wall friction coefficient = 10
end
)");
    scene =
      std::make_unique<StepScene<dim>>(name,
                                       StepScene<dim>::ContactFields::none);
    const double dt = 25 * 0.25 * scene->grid.cell_size()[0] /
                      scene->materials[0]->wave_speed();
    residual = std::make_unique<gmpm::ThetaResidual<dim>>(scene->context,
                                                          scene->grains,
                                                          dt,
                                                          0.5);
    x        = residual->initial_guess();
    F0.resize(x.size());
    residual->residual(x.data(), F0.data(), NonlinearSystem::Residual::newton);
    residual->residual(x.data(),
                       F0.data(),
                       NonlinearSystem::Residual::simplified);
    jacobian = std::make_unique<gmpm::solvers::ProbedJacobian>(
      *residual,
      x,
      F0,
      scene->prm.implicit_solver.perturbation,
      scene->prm.implicit_solver.characteristic_velocity,
      MPI_COMM_WORLD);
  }

  std::unique_ptr<StepScene<dim>>                scene;
  std::unique_ptr<gmpm::ThetaResidual<dim>>      residual;
  std::vector<double>                            x, F0;
  std::unique_ptr<gmpm::solvers::ProbedJacobian> jacobian;
};


double
max_abs(const Epetra_CrsMatrix &A)
{
  double m = 0;
  for (int i = 0; i < A.NumMyRows(); ++i)
    {
      int     n;
      double *values;
      int    *columns;
      A.ExtractMyRowView(i, n, values, columns);
      for (int k = 0; k < n; ++k)
        m = std::max(m, std::abs(values[k]));
    }
  return Utilities::MPI::max(m, MPI_COMM_WORLD);
}


/** The stand-alone V-cycle's convergence factor on the block. */
double
convergence_factor(Block                                    &block,
                   const gmpm::parameters::MultigridSmoother smoother)
{
  const auto V = gmpm::solvers::geometric_multigrid(*block.jacobian,
                                                    *block.residual,
                                                    10,
                                                    smoother);
  return convergence_factor(*block.jacobian, *V);
}


int
main(int argc, char **argv)
{
  MPILogInit         log(argc, argv);
  Block              block(16);
  const unsigned int n = block.x.size();
  deallog << "unknowns: " << Utilities::MPI::sum(n, MPI_COMM_WORLD)
          << ", stored entries: " << block.jacobian->n_nonzeros() << std::endl;

  // Assembled against matrix-free, Eq. (113).
  const std::vector<double> r   = pseudo_random(*block.jacobian, 1);
  const double              eps = gmpm::solvers::finite_difference_step(
    block.x,
    r,
    block.scene->prm.implicit_solver.perturbation,
    block.scene->prm.implicit_solver.characteristic_velocity,
    MPI_COMM_WORLD);
  std::vector<double> shifted(n), F(n), Jr, difference(n);
  for (unsigned int i = 0; i < n; ++i)
    shifted[i] = block.x[i] + eps * r[i];
  block.residual->residual(shifted.data(),
                           F.data(),
                           NonlinearSystem::Residual::simplified);
  block.jacobian->vmult(r, Jr);
  std::vector<double> matrix_free(n);
  for (unsigned int i = 0; i < n; ++i)
    {
      matrix_free[i] = (F[i] - block.F0[i]) / eps;
      difference[i]  = Jr[i] - matrix_free[i];
    }
  const double relative = norm(difference) / norm(matrix_free);
  deallog << "||J r - (F~(x + eps r) - F~(x)) / eps|| / ||J r|| < 1e-5: "
          << check(relative < 1e-5) << " (" << std::setprecision(2) << relative
          << ")" << std::setprecision(6) << std::endl;

  // Prolongation of a bilinear field, in fine lattice coordinates.
  std::vector<NonlinearSystem::Location> fine(n);
  for (unsigned int i = 0; i < n; ++i)
    fine[i] = block.residual->location(i);
  const gmpm::solvers::Prolongation P =
    gmpm::solvers::prolongation(fine,
                                block.residual->lattice(),
                                block.jacobian->matrix().RowMap());
  const auto bilinear = [](const NonlinearSystem::Location &l,
                           const double                     scale) {
    const double x = scale * l.node[0], y = scale * l.node[1];
    return (1. + l.component) * (0.3 + 0.7 * x - 1.3 * y + 0.1 * x * y);
  };
  std::vector<double> coarse_field(P.coarse.size()), fine_field(n);
  for (unsigned int k = 0; k < P.coarse.size(); ++k)
    coarse_field[k] = bilinear(P.coarse[k], 2.);
  Epetra_Vector coarse_vector(View, P.matrix->DomainMap(), coarse_field.data());
  Epetra_Vector fine_vector(View, P.matrix->RangeMap(), fine_field.data());
  P.matrix->Multiply(false, coarse_vector, fine_vector);
  double error = 0;
  for (unsigned int i = 0; i < n; ++i)
    error = std::max(error, std::abs(fine_field[i] - bilinear(fine[i], 1.)));
  error = Utilities::MPI::max(error, MPI_COMM_WORLD);
  deallog << "coarse unknowns: "
          << Utilities::MPI::sum<unsigned int>(P.coarse.size(), MPI_COMM_WORLD)
          << std::endl;
  deallog << "P reproduces a bilinear field: " << check(error < 1e-12)
          << std::endl;

  // P^T A P of a symmetric A.
  const Epetra_CrsMatrix &A         = block.jacobian->matrix();
  Epetra_CrsMatrix       *symmetric = nullptr;
  EpetraExt::MatrixMatrix::Add(A, false, 0.5, A, true, 0.5, symmetric);
  symmetric->FillComplete();
  Epetra_CrsMatrix AP(Copy, A.RowMap(), 0),
    coarse(Copy, P.matrix->DomainMap(), 0);
  EpetraExt::MatrixMatrix::Multiply(*symmetric, false, *P.matrix, false, AP);
  EpetraExt::MatrixMatrix::Multiply(*P.matrix, true, AP, false, coarse);
  Epetra_CrsMatrix *skew = nullptr;
  EpetraExt::MatrixMatrix::Add(coarse, false, 1., coarse, true, -1., skew);
  skew->FillComplete();
  deallog << "P^T A P symmetric: "
          << check(max_abs(*skew) < 1e-14 * max_abs(coarse)) << std::endl;
  delete symmetric;
  delete skew;

  // ILU(k): a converging stand-alone iteration at fill 0 and 2, and the
  // exact LU at the fill of the graph's bandwidth (on one rank; on several
  // each rank factors its own rows).
  const bool   one_rank = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1;
  const double bound    = one_rank ? 0.5 : 0.65;
  const auto   ilu_factor = [&](const unsigned int k) {
    return convergence_factor(*block.jacobian,
                              *gmpm::solvers::incomplete_lu(*block.jacobian,
                                                            k));
  };
  const double factor_0 = ilu_factor(0), factor_2 = ilu_factor(2);
  deallog << std::setprecision(2) << "ILU(0) stand-alone factor < " << bound
          << ": " << check(factor_0 < bound) << " (" << factor_0 << ")"
          << std::endl;
  deallog << "ILU(2) stand-alone factor below that of ILU(0): "
          << check(factor_2 < factor_0) << " (" << factor_2 << ")" << std::endl;
  if (one_rank)
    {
      const auto full       = gmpm::solvers::incomplete_lu(*block.jacobian, 16);
      std::vector<double> b = pseudo_random(*block.jacobian, 5), z(n), Az;
      Epetra_Vector       B(View, A.RowMap(), b.data());
      Epetra_Vector       Z(View, A.RowMap(), z.data());
      full->ApplyInverse(B, Z);
      block.jacobian->vmult(z, Az);
      for (unsigned int i = 0; i < n; ++i)
        Az[i] -= b[i];
      const double defect = norm(Az) / norm(b);
      deallog << "ILU(16) is the exact LU, ||A ILU^-1 b - b|| / ||b|| < 1e-12: "
              << check(defect < 1e-12) << " (" << defect << ")" << std::endl;
    }
  else
    {
      const double factor_16 = ilu_factor(16);
      deallog << "ILU(16) of each rank's rows, stand-alone factor < " << bound
              << ": " << check(factor_16 < bound) << " (" << factor_16 << ")"
              << std::endl;
    }
  deallog << std::setprecision(6);

  // Stand-alone V-cycle (16^2 has too few unknowns for a coarse level),
  // smoothed by Chebyshev and by ILU(0).
  using gmpm::parameters::MultigridSmoother;
  const double ilu_bound = one_rank ? 0.05 : 0.25;
  double       first = 0, first_ilu = 0;
  for (const unsigned int cells : {32u, 64u, 128u})
    {
      Block        b(cells);
      const double factor = convergence_factor(b, MultigridSmoother::chebyshev);
      const double factor_ilu =
        convergence_factor(b, MultigridSmoother::incomplete_lu);
      if (cells == 32)
        {
          first     = factor;
          first_ilu = factor_ilu;
        }
      deallog << cells
              << "^2 cells: V-cycle factor < 0.2: " << check(factor < 0.2)
              << ", not above 1.1 x that of 32^2: "
              << check(factor <= 1.1 * first) << " (" << std::setprecision(2)
              << factor << ")" << std::setprecision(6) << std::endl;
      deallog << std::setprecision(2) << cells
              << "^2 cells: ILU(0)-smoothed V-cycle factor < " << ilu_bound
              << ": " << check(factor_ilu < ilu_bound)
              << ", not above 1.1 x that of 32^2: "
              << check(factor_ilu <= 1.1 * first_ilu) << " (" << factor_ilu
              << ")" << std::setprecision(6) << std::endl;
    }
}
