#ifndef gmpm_solvers_newton_krylov_h
#define gmpm_solvers_newton_krylov_h

#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/solvers/nonlinear_system.h>

#include <memory>
#include <mpi.h>
#include <string>
#include <vector>

namespace gmpm
{
  namespace solvers
  {
    /** What one Newton-Krylov solve did (the same on every rank). */
    struct SolveReport
    {
      bool         converged            = false;
      unsigned int newton_iterations    = 0;
      unsigned int linear_iterations    = 0;
      unsigned int residual_evaluations = 0;
      /** Preconditioner builds (probings) in this solve. */
      unsigned int preconditioner_builds = 0;
      /** With contact by iterate: Jacobians composed (and factorized or
       *  coarsened) at Newton iterates in this solve. */
      unsigned int preconditioner_compositions = 0;
      /** With Krylov operator = probed Jacobian: solves that went on
       *  matrix-free because an iteration did not contract ||F||. */
      unsigned int matrix_free_fallbacks = 0;
      /** ||F||_2 / F_scale at the last iterate, Eq. (96). */
      double relative_residual = 0;
      /** Why the solve failed (empty if converged). */
      std::string failure;
    };


    /**
     * What the preconditioner keeps between solves: the probed weighted
     * Jacobi diagonal (115), or the probed Jacobian and its multigrid
     * hierarchy. The caller invalidates it; a solve that finds it invalid
     * probes and builds it again in its first Newton iteration. Whether it
     * is valid must be the same on every rank.
     */
    class PreconditionerState
    {
    public:
      PreconditionerState();
      ~PreconditionerState();

      /** The next solve builds the preconditioner anew. */
      void
      invalidate();

      bool
      valid() const;

      /** Builds so far (the same on every rank). */
      unsigned int
      n_builds() const;

      /** What is kept, defined with the solver (it holds Trilinos types). */
      struct Data;

    private:
      friend class NewtonKrylov;
      std::unique_ptr<Data> data;
    };


    /**
     * Jacobian-free Newton-Krylov (Section 5) with Trilinos NOX: Newton
     * with full steps or a line search (Line search); flexible GMRES
     * (FlexibleGmres, Belos) on J dv = -F
     * with J r from the finite difference (101)-(102) and at most
     * 'Maximum linear iterations' Krylov vectors; forcing term (103)-(104);
     * optionally right-preconditioned (107) by weighted Jacobi (112)-(115) or
     * by a multigrid V-cycle on the probed Jacobian (ProbedJacobian) of the
     * system's preconditioned residual (NonlinearSystem::
     * preconditioned_residual()). Trilinos types stay in the
     * implementation.
     */
    class NewtonKrylov
    {
    public:
      NewtonKrylov(const parameters::ImplicitSolver &parameters,
                   const MPI_Comm                    communicator);

      /**
       * Solve F(x) = 0 from the initial guess @p x (overwritten by the last
       * iterate) until ||F||_2 < tol F_scale, Eq. (96), with the
       * preconditioner kept in @p preconditioner (built if it is not
       * valid). Collective.
       */
      SolveReport
      solve(NonlinearSystem     &system,
            std::vector<double> &x,
            const double         F_scale,
            PreconditionerState &preconditioner) const;

    private:
      const parameters::ImplicitSolver &parameters;
      const MPI_Comm                    communicator;
    };
  } // namespace solvers
} // namespace gmpm

#endif
