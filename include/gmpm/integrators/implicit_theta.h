#ifndef gmpm_integrators_implicit_theta_h
#define gmpm_integrators_implicit_theta_h

#include <gmpm/integrators/step_context.h>
#include <gmpm/integrators/time_integrator.h>
#include <gmpm/integrators/time_step_controller.h>
#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/solvers/newton_krylov.h>

namespace gmpm
{
  /**
   * The implicit theta scheme, Eqs. (38)-(43): the grid velocities
   * v^theta of all grains solve ThetaResidual = 0 by Jacobian-free
   * Newton-Krylov (Sections 5-7); then the points take the strain, volume
   * and stress at level 1, the velocity increment (43) and move with
   * v^theta (42). If Newton fails, dt is halved and the step retried from
   * the same committed state (Section 8.2), up to 'Maximum halvings'
   * times; after that the step throws a message naming the time, dt and
   * the failure. The probed preconditioner is reused for 'Preconditioner
   * rebuild interval' steps while the unknowns stay the same and dt
   * within 10 %.
   */
  template <int dim>
  class ImplicitTheta : public TimeIntegrator<dim>
  {
  public:
    using typename TimeIntegrator<dim>::Grains;

    /** Halvings are asked of @p time_step_controller. */
    ImplicitTheta(const StepContext<dim>           &context,
                  const parameters::ImplicitSolver &parameters,
                  const TimeStepController<dim>    &time_step_controller,
                  const MPI_Comm                    communicator);

    StepReport
    step(const double time, const double dt, Grains &grains) override;

    void
    discard_reused_state() override;

  private:
    const StepContext<dim>           &context;
    const parameters::ImplicitSolver &parameters;
    const TimeStepController<dim>    &time_step_controller;
    const solvers::NewtonKrylov       solver;
    /** The preconditioner, with the dt and unknowns it was probed for. */
    solvers::PreconditionerState preconditioner;
    double                       preconditioner_dt = 0;
    std::vector<unsigned int>    preconditioner_layout;
    unsigned int                 steps_since_probing = 0;
  };
} // namespace gmpm

#endif
