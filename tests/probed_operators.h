#ifndef gmpm_tests_probed_operators_h
#define gmpm_tests_probed_operators_h

// Checks on probed Jacobians and the preconditioners built on them, shared
// by the multigrid tests.

#include <gmpm/integrators/theta_residual.h>
#include <gmpm/solvers/probed_jacobian.h>

#include <deal.II/base/mpi.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_Operator.h>
#include <Epetra_Vector.h>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "step_scene.h"
#include "tests.h"

/** The 2-norm of a distributed vector over MPI_COMM_WORLD. */
inline double
norm(const std::vector<double> &v)
{
  double s = 0;
  for (const double a : v)
    s += a * a;
  return std::sqrt(dealii::Utilities::MPI::sum(s, MPI_COMM_WORLD));
}


/**
 * A vector of the local rows of @p A with entries in [-1, 1] that depend
 * on the global index only, so that 1 and N ranks see the same vector.
 */
inline std::vector<double>
pseudo_random(const gmpm::solvers::ProbedJacobian &A, const unsigned int seed)
{
  const int           first = A.matrix().RowMap().MinMyGID();
  std::vector<double> r(A.matrix().NumMyRows());
  for (unsigned int i = 0; i < r.size(); ++i)
    r[i] = std::sin(1.7 * (i + first) + seed) * std::cos(0.3 * (i + first));
  return r;
}


/**
 * Residual reduction per cycle of the stand-alone iteration y += V (b - A
 * y) from y = 0, 10 cycles, with b = pseudo_random(A, 3).
 */
inline double
convergence_factor(const gmpm::solvers::ProbedJacobian &A,
                   const Epetra_Operator               &V)
{
  const std::vector<double> b = pseudo_random(A, 3);
  const unsigned int        n = b.size();
  std::vector<double>       y(n, 0.), r = b, Ay, z(n);
  const double              r0 = norm(r);
  for (unsigned int k = 0; k < 10; ++k)
    {
      Epetra_Vector R(View, A.matrix().RowMap(), r.data());
      Epetra_Vector Z(View, A.matrix().RowMap(), z.data());
      V.ApplyInverse(R, Z);
      for (unsigned int i = 0; i < n; ++i)
        y[i] += z[i];
      A.vmult(y, Ay);
      for (unsigned int i = 0; i < n; ++i)
        r[i] = b[i] - Ay[i];
    }
  return std::pow(norm(r) / r0, 0.1);
}


/**
 * A two-grain 2D scene @p text (written to the file @p name) at dt = @p factor 0.25 dx / c of its stiffest
 * material; its residuals (per grain, contact, contact by iterate) and
 * probed Jacobians at the predictor (by iterate: the composed one).
 */
struct TwoGrains
{
  TwoGrains(const std::string &name,
            const std::string &text,
            const double       factor)
  {
    write_file(name, text);
    scene =
      std::make_unique<StepScene<2>>(name,
                                     StepScene<2>::ContactFields::normals);
    dt = factor * 0.25 * scene->grid.cell_size()[0] / scene->max_wave_speed();
    using Coupling = gmpm::parameters::PreconditionerCoupling;
    for (const Coupling coupling :
         {Coupling::per_grain, Coupling::contact, Coupling::contact_by_iterate})
      residual.push_back(std::make_unique<gmpm::ThetaResidual<2>>(
        scene->context, scene->grains, dt, 0.5, coupling));
    x = residual[0]->initial_guess();
    F.resize(x.size());
    for (unsigned int c = 0; c < 3; ++c)
      {
        std::vector<double> F0(x.size());
        residual[c]->residual(x.data(),
                              F.data(),
                              gmpm::solvers::NonlinearSystem::Residual::newton);
        residual[c]->residual(x.data(),
                              F0.data(),
                              residual[c]->preconditioned_residual());
        jacobian.push_back(std::make_unique<gmpm::solvers::ProbedJacobian>(
          *residual[c],
          x,
          F0,
          scene->prm.implicit_solver.perturbation,
          scene->prm.implicit_solver.characteristic_velocity,
          MPI_COMM_WORLD));
      }
    // By iterate: the uncorrected Jacobian composed with the corrections
    // at x, J = M - C (M - J_u).
    std::vector<gmpm::solvers::NonlinearSystem::MatrixEntry> C;
    residual[2]->correction_jacobian(
      x,
      scene->prm.implicit_solver.perturbation,
      scene->prm.implicit_solver.characteristic_velocity,
      C);
    std::vector<double> mass(x.size());
    for (unsigned int i = 0; i < x.size(); ++i)
      mass[i] = residual[2]->fallback_diagonal(i);
    jacobian[2] =
      std::make_unique<gmpm::solvers::ProbedJacobian>(*jacobian[2], C, mass);
  }

  /** J r of GMRES: the linearized Newton residual's difference quotient. */
  std::vector<double>
  matrix_free(const std::vector<double> &r)
  {
    const double eps = gmpm::solvers::finite_difference_step(
      x,
      r,
      scene->prm.implicit_solver.perturbation,
      scene->prm.implicit_solver.characteristic_velocity,
      MPI_COMM_WORLD);
    std::vector<double> shifted(x.size()), Fr(x.size()), Jr(x.size());
    for (unsigned int i = 0; i < x.size(); ++i)
      shifted[i] = x[i] + eps * r[i];
    residual[1]->residual(shifted.data(),
                          Fr.data(),
                          gmpm::solvers::NonlinearSystem::Residual::linearized);
    for (unsigned int i = 0; i < x.size(); ++i)
      Jr[i] = (Fr[i] - F[i]) / eps;
    return Jr;
  }

  std::unique_ptr<StepScene<2>>                               scene;
  double                                                      dt = 0;
  std::vector<std::unique_ptr<gmpm::ThetaResidual<2>>>        residual;
  std::vector<double>                                         x, F;
  std::vector<std::unique_ptr<gmpm::solvers::ProbedJacobian>> jacobian;
};

#endif
