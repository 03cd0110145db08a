#ifndef gmpm_solvers_flexible_gmres_h
#define gmpm_solvers_flexible_gmres_h

#include <Epetra_Operator.h>
#include <NOX_Epetra_Interface_Jacobian.H>
#include <NOX_Epetra_Interface_Preconditioner.H>
#include <NOX_Epetra_LinearSystem.H>
#include <Teuchos_RCP.hpp>

namespace gmpm
{
  namespace solvers
  {
    /**
     * The linear solve J dv = -F of each Newton iteration (Eq. (103)):
     * flexible GMRES (Belos), right-preconditioned, without restart, to
     * ||r|| <= eta ||r0|| with eta = max(gamma, tau / (2 ||F||)): gamma
     * the "Tolerance" the Newton direction sets (Eisenstat-Walker or
     * constant), tau the ||F|| at which Newton stops. The second term
     * keeps the last Newton iteration from solving for more than it
     * needs: a linear residual of tau / 2 already takes ||F|| below tau
     * where the linear model holds (the safeguard against oversolving of
     * Kelley, Iterative Methods for Linear and Nonlinear Equations, SIAM
     * 1995, Sec. 6.3).
     *
     * Flexible GMRES keeps the preconditioned Krylov vectors z_i = M^-1 v_i,
     * so the update is sum y_i z_i: no further preconditioner application,
     * and convergence is judged on the GMRES residual estimate, with no
     * product J x of the solution to check it. Each such product is one
     * residual evaluation of the matrix-free J (Eq. (101)), and so is a
     * V-cycle's worth of work: right-preconditioned GMRES with a true
     * residual check (AztecOO) costs one more of each per Newton iteration
     * for the same iterates. Flexible GMRES also allows a preconditioner
     * that is not exactly linear: weighted Jacobi with several sweeps,
     * whose finite-difference products (113) take their step from the
     * vector they act on.
     *
     * Without a preconditioner Belos runs plain GMRES (the same
     * iterates).
     */
    class FlexibleGmres : public NOX::Epetra::LinearSystem
    {
    public:
      /**
       * @p preconditioner_interface and @p preconditioner may be null
       * (no preconditioner). @p newton_tolerance is tau, the ||F|| at which
       * Newton stops (0: eta = gamma).
       */
      FlexibleGmres(const Teuchos::RCP<NOX::Epetra::Interface::Jacobian>
                                                        &jacobian_interface,
                    const Teuchos::RCP<Epetra_Operator> &jacobian,
                    const Teuchos::RCP<NOX::Epetra::Interface::Preconditioner>
                      &preconditioner_interface,
                    const Teuchos::RCP<Epetra_Operator> &preconditioner,
                    const double                         newton_tolerance);

      /** GMRES iterations over all solves so far. */
      int
      getLinearItersTotal() override;

      int
      getLinearItersLastSolve() override;

      int
      getNumLinearSolves() override;

      double
      getAchievedTol() override;

      bool
      applyJacobian(const NOX::Epetra::Vector &input,
                    NOX::Epetra::Vector       &result) const override;

      /** Not available for the matrix-free J: returns false. */
      bool
      applyJacobianTranspose(const NOX::Epetra::Vector &input,
                             NOX::Epetra::Vector       &result) const override;

      /**
       * Solve J result = input with "Max Iterations" and "Tolerance" of
       * @p params; their "Output" sublist receives "Number of Linear
       * Iterations" and "Achieved Tolerance", as NOX reads them. Returns
       * whether the tolerance was met.
       */
      bool
      applyJacobianInverse(Teuchos::ParameterList    &params,
                           const NOX::Epetra::Vector &input,
                           NOX::Epetra::Vector       &result) override;

      bool
      applyRightPreconditioning(bool                       use_transpose,
                                Teuchos::ParameterList    &params,
                                const NOX::Epetra::Vector &input,
                                NOX::Epetra::Vector &result) const override;

      /** No scaling of the linear system. */
      Teuchos::RCP<NOX::Epetra::Scaling>
      getScaling() override;

      void
      resetScaling(const Teuchos::RCP<NOX::Epetra::Scaling> &) override;

      bool
      computeJacobian(const NOX::Epetra::Vector &x) override;

      bool
      createPreconditioner(const NOX::Epetra::Vector &x,
                           Teuchos::ParameterList    &p,
                           bool recompute_graph) const override;

      bool
      destroyPreconditioner() const override;

      bool
      recomputePreconditioner(
        const NOX::Epetra::Vector &x,
        Teuchos::ParameterList    &linear_solver_params) const override;

      /**
       * Rebuild: the preconditioner is asked in every Newton iteration and
       * decides itself whether to probe again.
       */
      PreconditionerReusePolicyType
      getPreconditionerPolicy(bool advance_reuse_counter = true) override;

      bool
      isPreconditionerConstructed() const override;

      bool
      hasPreconditioner() const override;

      Teuchos::RCP<const Epetra_Operator>
      getJacobianOperator() const override;

      Teuchos::RCP<Epetra_Operator>
      getJacobianOperator() override;

      Teuchos::RCP<const Epetra_Operator>
      getGeneratedPrecOperator() const override;

      Teuchos::RCP<Epetra_Operator>
      getGeneratedPrecOperator() override;

      /** The operators are fixed at construction: no effect. */
      void
      setJacobianOperatorForSolve(
        const Teuchos::RCP<const Epetra_Operator> &) override;

      void
      setPrecOperatorForSolve(
        const Teuchos::RCP<const Epetra_Operator> &) override;

    private:
      const Teuchos::RCP<NOX::Epetra::Interface::Jacobian> jacobian_interface;
      const Teuchos::RCP<Epetra_Operator>                  jacobian;
      const Teuchos::RCP<NOX::Epetra::Interface::Preconditioner>
                                          preconditioner_interface;
      const Teuchos::RCP<Epetra_Operator> preconditioner;
      const double                        newton_tolerance;

      mutable bool preconditioner_constructed = false;
      int          total_iterations           = 0;
      int          last_iterations            = 0;
      int          n_solves                   = 0;
      double       achieved_tolerance         = 0;
    };
  } // namespace solvers
} // namespace gmpm

#endif
