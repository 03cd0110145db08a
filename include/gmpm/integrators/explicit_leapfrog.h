#ifndef gmpm_integrators_explicit_leapfrog_h
#define gmpm_integrators_explicit_leapfrog_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/integrators/step_context.h>
#include <gmpm/integrators/time_integrator.h>

#include <deal.II/base/tensor.h>

namespace gmpm
{
  /**
   * The explicit leapfrog step of Section 3.3, Eqs. (44)-(47), (42)-(43),
   * starting from grid fields already transferred from the particles:
   *
   * 1. the contact, bond and wall conditions imposed on the transferred
   *    velocity v^0 (Eqs. (49)-(55) with f = 0, walls and drivers at t^n),
   *    unless @p stress_velocity is 'transferred';
   * 2. strain increment, volume and stress at the half step (44)-(46) from
   *    that v^0, and the internal force;
   * 3. trial momentum m v~^1 = m v^0 + dt (f_int + m g), Eq. (47) with f = 0;
   * 4. contact between grains, then walls, fix the normal approach and
   *    friction, Eqs. (49)-(55) with phi = 1; driven grains take m v(t+dt);
   * 5. particles take the velocity increment (43) from the transferred v^0
   *    to v^1 and move with v^1 (42).
   */
  template <int dim>
  class ExplicitLeapfrog : public TimeIntegrator<dim>
  {
  public:
    using typename TimeIntegrator<dim>::Grains;

    ExplicitLeapfrog(const StepContext<dim>                  &context,
                     const parameters::ExplicitStressVelocity stress_velocity);

    StepReport
    step(const double time, const double dt, Grains &grains) override;

  private:
    const StepContext<dim>                  &context;
    const parameters::ExplicitStressVelocity stress_velocity;
  };
} // namespace gmpm

#endif
