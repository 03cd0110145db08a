#include <gmpm/solvers/flexible_gmres.h>

#include <BelosBlockGmresSolMgr.hpp>
#include <BelosEpetraAdapter.hpp>
#include <BelosLinearProblem.hpp>
#include <Epetra_MultiVector.h>
#include <Epetra_Vector.h>
#include <NOX_Epetra_Vector.H>
#include <Teuchos_ParameterList.hpp>
#include <algorithm>

namespace gmpm
{
  namespace solvers
  {
    FlexibleGmres::FlexibleGmres(
      const Teuchos::RCP<NOX::Epetra::Interface::Jacobian> &jacobian_interface,
      const Teuchos::RCP<Epetra_Operator>                  &jacobian,
      const Teuchos::RCP<NOX::Epetra::Interface::Preconditioner>
                                          &preconditioner_interface,
      const Teuchos::RCP<Epetra_Operator> &preconditioner,
      const double                         newton_tolerance)
      : jacobian_interface(jacobian_interface)
      , jacobian(jacobian)
      , preconditioner_interface(preconditioner_interface)
      , preconditioner(preconditioner)
      , newton_tolerance(newton_tolerance)
    {}


    int
    FlexibleGmres::getLinearItersTotal()
    {
      return total_iterations;
    }


    int
    FlexibleGmres::getLinearItersLastSolve()
    {
      return last_iterations;
    }


    int
    FlexibleGmres::getNumLinearSolves()
    {
      return n_solves;
    }


    double
    FlexibleGmres::getAchievedTol()
    {
      return achieved_tolerance;
    }


    bool
    FlexibleGmres::applyJacobian(const NOX::Epetra::Vector &input,
                                 NOX::Epetra::Vector       &result) const
    {
      return jacobian->Apply(input.getEpetraVector(),
                             result.getEpetraVector()) == 0;
    }


    bool
    FlexibleGmres::applyJacobianTranspose(const NOX::Epetra::Vector &,
                                          NOX::Epetra::Vector &) const
    {
      return false;
    }


    bool
    FlexibleGmres::applyJacobianInverse(Teuchos::ParameterList    &params,
                                        const NOX::Epetra::Vector &input,
                                        NOX::Epetra::Vector       &result)
    {
      using Problem =
        Belos::LinearProblem<double, Epetra_MultiVector, Epetra_Operator>;
      using Solver =
        Belos::BlockGmresSolMgr<double, Epetra_MultiVector, Epetra_Operator>;
      const int max_iterations = params.get("Max Iterations", 10);

      auto belos = Teuchos::rcp(new Teuchos::ParameterList);
      belos->set("Flexible Gmres", true);
      belos->set("Num Blocks", max_iterations);
      belos->set("Maximum Iterations", max_iterations);
      belos->set("Maximum Restarts", 0);
      // eta = max(gamma, tau / (2 ||F||)), Eq. (103) with Kelley's
      // safeguard; the right-hand side is -F.
      double eta    = params.get("Tolerance", 1e-2);
      double F_norm = 0;
      input.getEpetraVector().Norm2(&F_norm);
      if (F_norm > 0)
        eta = std::max(eta, 0.5 * newton_tolerance / F_norm);
      belos->set("Convergence Tolerance", eta);
      belos->set("Implicit Residual Scaling", "Norm of Initial Residual");
      belos->set("Verbosity", int(Belos::Errors));

      Epetra_Vector &x = result.getEpetraVector();
      x.PutScalar(0.);
      const auto rhs = Teuchos::rcpFromRef(
        static_cast<const Epetra_MultiVector &>(input.getEpetraVector()));
      auto problem = Teuchos::rcp(
        new Problem(jacobian,
                    Teuchos::rcpFromRef(static_cast<Epetra_MultiVector &>(x)),
                    rhs));
      // From x = 0 the initial residual is the right-hand side: no product
      // with the Jacobian.
      problem->setInitResVec(rhs);
      // Without a right preconditioner Belos runs plain GMRES, whose
      // iterates flexible GMRES with the identity would repeat.
      if (!preconditioner.is_null())
        problem->setRightPrec(
          Teuchos::rcp(new Belos::EpetraPrecOp(preconditioner)));
      problem->setProblem();

      Solver                  solver(problem, belos);
      const Belos::ReturnType outcome = solver.solve();
      last_iterations                 = solver.getNumIters();
      achieved_tolerance              = solver.achievedTol();
      total_iterations += last_iterations;
      ++n_solves;
      Teuchos::ParameterList &output = params.sublist("Output");
      output.set("Number of Linear Iterations", last_iterations);
      output.set("Achieved Tolerance", achieved_tolerance);
      return outcome == Belos::Converged;
    }


    bool
    FlexibleGmres::applyRightPreconditioning(bool use_transpose,
                                             Teuchos::ParameterList &,
                                             const NOX::Epetra::Vector &input,
                                             NOX::Epetra::Vector &result) const
    {
      if (use_transpose || preconditioner.is_null())
        return false;
      return preconditioner->ApplyInverse(input.getEpetraVector(),
                                          result.getEpetraVector()) == 0;
    }


    Teuchos::RCP<NOX::Epetra::Scaling>
    FlexibleGmres::getScaling()
    {
      return Teuchos::null;
    }


    void
    FlexibleGmres::resetScaling(const Teuchos::RCP<NOX::Epetra::Scaling> &)
    {}


    bool
    FlexibleGmres::computeJacobian(const NOX::Epetra::Vector &x)
    {
      return jacobian_interface->computeJacobian(x.getEpetraVector(),
                                                 *jacobian);
    }


    bool
    FlexibleGmres::createPreconditioner(const NOX::Epetra::Vector &x,
                                        Teuchos::ParameterList    &p,
                                        bool) const
    {
      preconditioner_constructed = true;
      if (preconditioner_interface.is_null())
        return true;
      return preconditioner_interface->computePreconditioner(
        x.getEpetraVector(), *preconditioner, &p);
    }


    bool
    FlexibleGmres::destroyPreconditioner() const
    {
      preconditioner_constructed = false;
      return true;
    }


    bool
    FlexibleGmres::recomputePreconditioner(const NOX::Epetra::Vector &x,
                                           Teuchos::ParameterList    &p) const
    {
      return createPreconditioner(x, p, false);
    }


    NOX::Epetra::LinearSystem::PreconditionerReusePolicyType
    FlexibleGmres::getPreconditionerPolicy(bool)
    {
      return PRPT_REBUILD;
    }


    bool
    FlexibleGmres::isPreconditionerConstructed() const
    {
      return preconditioner_constructed;
    }


    bool
    FlexibleGmres::hasPreconditioner() const
    {
      return !preconditioner_interface.is_null();
    }


    Teuchos::RCP<const Epetra_Operator>
    FlexibleGmres::getJacobianOperator() const
    {
      return jacobian;
    }


    Teuchos::RCP<Epetra_Operator>
    FlexibleGmres::getJacobianOperator()
    {
      return jacobian;
    }


    Teuchos::RCP<const Epetra_Operator>
    FlexibleGmres::getGeneratedPrecOperator() const
    {
      return preconditioner;
    }


    Teuchos::RCP<Epetra_Operator>
    FlexibleGmres::getGeneratedPrecOperator()
    {
      return preconditioner;
    }


    void
    FlexibleGmres::setJacobianOperatorForSolve(
      const Teuchos::RCP<const Epetra_Operator> &)
    {}


    void
    FlexibleGmres::setPrecOperatorForSolve(
      const Teuchos::RCP<const Epetra_Operator> &)
    {}
  } // namespace solvers
} // namespace gmpm
