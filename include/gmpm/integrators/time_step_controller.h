#ifndef gmpm_integrators_time_step_controller_h
#define gmpm_integrators_time_step_controller_h

#include <gmpm/integrators/time_integrator.h>
#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/parameters/time_integration.h>

#include <limits>

namespace gmpm
{
  /**
   * The time step of every step, chosen in one place (Section 8.2):
   * - 'Time step control = fixed': the given step;
   * - otherwise the CFL step alpha dx / s of Eq. (122) with the fastest
   *   material's wave speed, times 'Maximum time step factor' for the
   *   implicit scheme, such that no point or wall moves more than alpha
   *   cells and no point's strain grows by more than the 'Maximum strain
   *   increment' in one step (119), (123);
   * - halved when the implicit step fails, at most 'Maximum halvings' times;
   *   after halvings it grows back by at most a factor 2 per step;
   * - the last step ends at the end time.
   */
  template <int dim>
  class TimeStepController
  {
  public:
    /** @p min_cell_size (m), @p max_wave_speed (m/s) of the materials. */
    TimeStepController(const parameters::TimeIntegration<dim> &time,
                       const parameters::ImplicitSolver       &implicit,
                       const double                            min_cell_size,
                       const double                            max_wave_speed);

    /**
     * The step from @p time (s) when the fastest point and wall move at
     * @p max_speed (m/s) and the largest strain rate is
     * @p max_strain_rate (1/s).
     */
    double
    time_step(const double time,
              const double max_speed,
              const double max_strain_rate) const;

    /**
     * The step to retry after the attempts @p failed from @p time, the
     * last of which tried dt: dt / 2. Throws a message naming the time, the
     * step and the last failure once 'Maximum halvings' attempts failed.
     */
    double
    halved(const double                                  time,
           const std::vector<StepReport::FailedAttempt> &failed) const;

    /** The CFL step alpha dx / s of Eq. (122) (s). */
    double
    cfl_step() const;

    /** After a step: one that was halved grows back from its dt. */
    void
    step_taken(const StepReport &report);

    /** The grow-back limit (checkpoints). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &limit;
    }

  private:
    const parameters::TimeIntegration<dim> &time_parameters;
    const parameters::ImplicitSolver       &implicit;
    const double                            min_cell_size;
    /** alpha dx / s, Eq. (122) (s). */
    const double cfl_time_step;
    /** Upper bound on dt while it grows back after halvings (s). */
    double limit = std::numeric_limits<double>::infinity();
  };
} // namespace gmpm

#endif
