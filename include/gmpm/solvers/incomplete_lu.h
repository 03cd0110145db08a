#ifndef gmpm_solvers_incomplete_lu_h
#define gmpm_solvers_incomplete_lu_h

#include <gmpm/solvers/probed_jacobian.h>

#include <memory>

class Epetra_CrsMatrix;
class Epetra_Operator;

namespace gmpm
{
  namespace solvers
  {
    /**
     * The incomplete LU factorization ILU(k) (Trilinos Ifpack) of the
     * probed Jacobian @p jacobian, which must outlive it: the fill of the
     * factors is limited to the entries reached within @p fill_level levels
     * of the matrix graph, so its cost grows with the entries of J, not
     * with the fill-in of the exact LU. On several ranks each rank factors
     * its own rows (block Jacobi over the ranks, no overlap), so the
     * preconditioner depends on the partition. ApplyInverse() is one
     * forward and backward substitution. Collective.
     */
    std::unique_ptr<Epetra_Operator>
    incomplete_lu(const ProbedJacobian &jacobian,
                  const unsigned int    fill_level);

    /** The same of the matrix @p A, which must outlive it. */
    std::unique_ptr<Epetra_Operator>
    incomplete_lu(const Epetra_CrsMatrix &A, const unsigned int fill_level);
  } // namespace solvers
} // namespace gmpm

#endif
