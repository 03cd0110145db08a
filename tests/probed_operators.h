#ifndef gmpm_tests_probed_operators_h
#define gmpm_tests_probed_operators_h

// Checks on probed Jacobians and the preconditioners built on them, shared
// by the multigrid tests.

#include <gmpm/solvers/probed_jacobian.h>

#include <deal.II/base/mpi.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_Operator.h>
#include <Epetra_Vector.h>
#include <cmath>
#include <vector>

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

#endif
