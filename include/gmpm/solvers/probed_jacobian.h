#ifndef gmpm_solvers_probed_jacobian_h
#define gmpm_solvers_probed_jacobian_h

#include <gmpm/solvers/nonlinear_system.h>

#include <cstdint>
#include <memory>
#include <mpi.h>
#include <vector>

class Epetra_CrsMatrix;
class Epetra_Map;
class Epetra_MpiComm;

namespace gmpm
{
  namespace solvers
  {
    /**
     * The Jacobian J~ of the preconditioned residual (the simplified one
     * (114), or the Newton residual linearized on its branch), assembled by
     * probing with the colours of the system: the n_colours() evaluations
     * that give the weighted Jacobi diagonal (115) give every entry, since
     * two unknowns of one colour never share a row. Rows are distributed as
     * the unknowns; a non-positive or non-finite diagonal entry takes
     * fallback_diagonal(), as in probe_diagonal(). Input of the multigrid
     * preconditioners.
     */
    class ProbedJacobian
    {
    public:
      /**
       * Probe at @p x; @p F0 is the preconditioned residual at @p x, after a
       * newton evaluation at @p x; @p b and @p v_char as in
       * finite_difference_step(). Collective.
       */
      ProbedJacobian(NonlinearSystem           &system,
                     const std::vector<double> &x,
                     const std::vector<double> &F0,
                     const double               b,
                     const double               v_char,
                     const MPI_Comm             communicator);

      /**
       * The Jacobian of the Newton residual on an iterate's branch from that
       * of the uncorrected residual: J = M - C (M - @p uncorrected), with M
       * = diag(@p mass) on the local unknowns and C given by @p correction
       * (NonlinearSystem::correction_jacobian(), rows local). Collective.
       */
      ProbedJacobian(
        const ProbedJacobian                            &uncorrected,
        const std::vector<NonlinearSystem::MatrixEntry> &correction,
        const std::vector<double>                       &mass);

      ~ProbedJacobian();

      /** @p dst = J~ @p src on the local unknowns. Collective. */
      void
      vmult(const std::vector<double> &src, std::vector<double> &dst) const;

      /** The local rows' diagonal entries. */
      std::vector<double>
      diagonal() const;

      /** Stored entries on all ranks. */
      std::int64_t
      n_nonzeros() const;

      const Epetra_CrsMatrix &
      matrix() const;

    private:
      std::unique_ptr<Epetra_MpiComm>   comm;
      std::unique_ptr<Epetra_Map>       map;
      std::unique_ptr<Epetra_CrsMatrix> jacobian;
    };
  } // namespace solvers
} // namespace gmpm

#endif
