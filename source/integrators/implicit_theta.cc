#include <gmpm/integrators/implicit_theta.h>
#include <gmpm/integrators/theta_residual.h>
#include <gmpm/integrators/trial_momentum.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

namespace gmpm
{
  template <int dim>
  ImplicitTheta<dim>::ImplicitTheta(
    const StepContext<dim>           &context,
    const parameters::ImplicitSolver &parameters,
    const TimeStepController<dim>    &time_step_controller,
    const MPI_Comm                    communicator)
    : context(context)
    , parameters(parameters)
    , time_step_controller(time_step_controller)
    , solver(parameters, communicator)
  {}


  template <int dim>
  StepReport
  ImplicitTheta<dim>::step(const double time,
                           const double dt_requested,
                           Grains      &grains)
  {
    const double                           theta = parameters.theta;
    double                                 dt    = dt_requested;
    solvers::SolveReport                   totals;
    std::vector<double>                    x;
    std::vector<StepReport::FailedAttempt> failed_attempts;
    std::unique_ptr<ThetaResidual<dim>>    residual;
    for (;; dt = time_step_controller.halved(time, failed_attempts))
      {
        TimerOutput::Scope t(context.timer, "implicit solve");
        context.set_time(time + theta * dt);
        residual = std::make_unique<ThetaResidual<dim>>(
          context, grains, dt, theta, parameters.preconditioner_coupling);
        x = residual->initial_guess();
        if (!preconditioner.valid() ||
            std::abs(dt / preconditioner_dt - 1) > 0.1 ||
            steps_since_probing >= parameters.rebuild_interval ||
            (parameters.footprint_change ==
               parameters::FootprintChange::rebuild &&
             !residual->has_layout(preconditioner_layout)))
          {
            preconditioner.invalidate();
            preconditioner_dt     = dt;
            preconditioner_layout = residual->unknown_layout();
            steps_since_probing   = 0;
          }
        solvers::SolveReport attempt =
          solver.solve(*residual,
                       x,
                       parameters.characteristic_velocity *
                         residual->total_mass(),
                       preconditioner);
        totals.newton_iterations += attempt.newton_iterations;
        totals.linear_iterations += attempt.linear_iterations;
        totals.residual_evaluations += attempt.residual_evaluations;
        totals.preconditioner_builds += attempt.preconditioner_builds;
        totals.preconditioner_compositions +=
          attempt.preconditioner_compositions;
        totals.matrix_free_fallbacks += attempt.matrix_free_fallbacks;
        totals.relative_residual = attempt.relative_residual;
        // A converged iterate can still compress a point to V <= 0 (39)
        // through a node of tiny mass, whose velocity error the mass-
        // weighted residual (96) hardly sees: such a step is retried with
        // a smaller dt, like a Newton failure.
        const double volume_ratio =
          attempt.converged ? residual->min_volume_ratio() : 1.;
        if (attempt.converged && volume_ratio > 0)
          {
            totals.converged = true;
            break;
          }
        if (attempt.converged)
          {
            std::ostringstream message;
            message << "Newton converged, but a material point would be "
                       "compressed to V / V0 = "
                    << volume_ratio << " (Eq. (39))";
            attempt.failure = message.str();
          }
        failed_attempts.push_back({dt, attempt.failure});
      }

    ++steps_since_probing;
    // A preconditioner that let GMRES exceed the threshold in this step is
    // probed again in the next one, whatever the rebuild interval.
    if (parameters.rebuild_threshold > 0 &&
        totals.linear_iterations >
          parameters.rebuild_threshold * totals.newton_iterations)
      steps_since_probing = parameters.rebuild_interval;
    // So is a probed Jacobian that stopped contracting Newton (the solve
    // went on matrix-free).
    if (totals.matrix_free_fallbacks > 0)
      steps_since_probing = parameters.rebuild_interval;
    TimerOutput::Scope t(context.timer, "implicit commit");
    // The converged attempt's residual: same dt and unknowns.
    StepReport report = residual->commit(x);
    // A driven grain is a rigid body: its points move with v(t^n+theta),
    // the velocity the contact saw, and end the step at v(t^n+1). (The v^1
    // of Eq. (41), (v^theta - (1 - theta) v^0) / theta, would turn a jump of
    // v(t) within a step, a piston started at once, into an oscillation
    // about v(t) that theta = 1/2 never damps.)
    std::vector<std::optional<Tensor<1, dim>>> rigid_velocity(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (context.prescribed_motion.is_driven(g))
        rigid_velocity[g] = context.prescribed_motion.velocity(g);
    context.prescribed_motion.set_time(time + dt);
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (rigid_velocity[g])
        {
          context.prescribed_motion.impose_velocity(g,
                                                    *grains[g],
                                                    grains[g]->new_velocity());
          grains[g]->distribute(grains[g]->new_velocity());
        }
    const typename ParticleGridTransfer<dim>::TransferEnergy energy =
      context.transfer.grid_to_particles(dt, theta, grains, rigid_velocity);
    // Eq. (85): the theta - 1/2 term, kinetic and strain parts.
    report.theta_dissipation =
      (theta - 0.5) * (energy.grid_velocity_change + report.theta_dissipation);
    report.lumped_mass_dissipation = energy.lumped_mass_decrement;
    report.gravity_work            = gravity_work(context.body_force,
                                       context.prescribed_motion,
                                       energy.mass_displacement);
    report.driven_grain_work =
      grid_kinetic_energy_change(context.prescribed_motion, grains)
        .driven_grains;
    report.solver          = totals;
    report.failed_attempts = std::move(failed_attempts);
    return report;
  }


  template <int dim>
  void
  ImplicitTheta<dim>::discard_reused_state()
  {
    preconditioner.invalidate();
  }


  template class ImplicitTheta<2>;
  template class ImplicitTheta<3>;
} // namespace gmpm
