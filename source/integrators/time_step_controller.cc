#include <gmpm/integrators/time_step_controller.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <sstream>

namespace gmpm
{
  template <int dim>
  TimeStepController<dim>::TimeStepController(
    const parameters::TimeIntegration<dim> &time,
    const parameters::ImplicitSolver       &implicit,
    const double                            min_cell_size,
    const double                            max_wave_speed)
    : time_parameters(time)
    , implicit(implicit)
    , min_cell_size(min_cell_size)
    , cfl_time_step(time.cfl_number * min_cell_size /
                    max_wave_speed) // Eq. (122)
  {}


  template <int dim>
  double
  TimeStepController<dim>::time_step(const double time,
                                     const double max_speed,
                                     const double max_strain_rate) const
  {
    const parameters::TimeIntegration<dim> &p = time_parameters;
    double                                  dt;
    if (p.time_step_control == parameters::TimeStepControl::fixed)
      dt = p.fixed_time_step;
    else
      {
        dt = cfl_time_step;
        if (p.integrator == parameters::Integrator::implicit_theta)
          dt = std::min(implicit.max_time_step_factor * dt, limit);
        // Not in the paper: no point moves more than alpha cells towards a
        // wall or another point in one step, also when the material is
        // faster than its wave speed (then the contact could not stop it).
        if (max_speed > 0)
          dt = std::min(dt, p.cfl_number * min_cell_size / max_speed);
        if (max_strain_rate > 0) // Eqs. (119), (123)
          dt = std::min(dt, p.max_strain_increment / max_strain_rate);
      }
    const double time_eps = 1e-12 * p.end_time;
    if (time + dt > p.end_time - time_eps)
      dt = p.end_time - time;
    return dt;
  }


  template <int dim>
  double
  TimeStepController<dim>::halved(
    const double                                  time,
    const std::vector<StepReport::FailedAttempt> &failed) const
  {
    Assert(!failed.empty(), ExcInternalError());
    const StepReport::FailedAttempt &last = failed.back();
    if (failed.size() > implicit.max_halvings)
      {
        std::ostringstream message;
        message << "The implicit step from t = " << time
                << " s did not converge with dt = " << last.dt << " s after "
                << implicit.max_halvings
                << " halvings ('Implicit solver/Maximum halvings'): "
                << last.reason
                << ". Raise 'Implicit solver/Maximum Newton iterations' "
                   "or 'Maximum linear iterations', or lower 'Maximum "
                   "time step factor'.";
        AssertThrow(false, ExcMessage(message.str()));
      }
    return last.dt / 2;
  }


  template <int dim>
  double
  TimeStepController<dim>::cfl_step() const
  {
    return cfl_time_step;
  }


  template <int dim>
  void
  TimeStepController<dim>::step_taken(const StepReport &report)
  {
    limit = 2 * (report.failed_attempts.empty() ? limit : report.dt);
  }


  template class TimeStepController<2>;
  template class TimeStepController<3>;
} // namespace gmpm
