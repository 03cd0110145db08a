#ifndef gmpm_solvers_newton_krylov_h
#define gmpm_solvers_newton_krylov_h

#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/solvers/nonlinear_system.h>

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
      /** ||F||_2 / F_scale at the last iterate, Eq. (96). */
      double relative_residual = 0;
      /** Why the solve failed (empty if converged). */
      std::string failure;
    };


    /**
     * The probed weighted Jacobi diagonal (115), kept by the caller between
     * solves. valid must be the same on every rank; the solver probes when
     * it is false and then sets it.
     */
    struct JacobiDiagonal
    {
      std::vector<double> values;
      bool                valid = false;
    };


    /**
     * Jacobian-free Newton-Krylov (Section 5) with Trilinos NOX: Newton
     * with full steps; GMRES (AztecOO) on J dv = -F with J r from the
     * finite difference (101)-(102) and at most 'Maximum linear
     * iterations' Krylov vectors; forcing term (103)-(104); optionally
     * right-preconditioned by weighted Jacobi (107)-(115). Trilinos types
     * stay in the implementation.
     */
    class NewtonKrylov
    {
    public:
      NewtonKrylov(const parameters::ImplicitSolver &parameters,
                   const MPI_Comm                    communicator);

      /**
       * Solve F(x) = 0 from the initial guess @p x (overwritten by the last
       * iterate) until ||F||_2 < tol F_scale, Eq. (96), preconditioned with
       * @p diagonal (used with the weighted Jacobi preconditioner only).
       * Collective.
       */
      SolveReport
      solve(NonlinearSystem     &system,
            std::vector<double> &x,
            const double         F_scale,
            JacobiDiagonal      &diagonal) const;

    private:
      const parameters::ImplicitSolver &parameters;
      const MPI_Comm                    communicator;
    };
  } // namespace solvers
} // namespace gmpm

#endif
