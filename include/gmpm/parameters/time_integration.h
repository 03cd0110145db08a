#ifndef gmpm_parameters_time_integration_h
#define gmpm_parameters_time_integration_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    enum class Integrator
    {
      explicit_leapfrog,
      implicit_theta
    };

    enum class TimeStepControl
    {
      cfl,
      fixed
    };

    /** The grid velocity that sets the explicit strain increment (46). */
    enum class ExplicitStressVelocity
    {
      /** v^0 with the contact, bond and wall conditions imposed. */
      constrained,
      /** v^0 as transferred from the points (Eq. (46) read literally). */
      transferred
    };

    /** Artificial damping of the grid velocities (off by default). */
    enum class Damping
    {
      none,
      /** f_d = -c m v at every node (mass-proportional, c in 1/s). */
      viscous
    };

    /** Subsection "Time integration" (Sections 3.3 and 8.1). */
    template <int dim>
    struct TimeIntegration
    {
      Integrator             integrator;
      ExplicitStressVelocity explicit_stress_velocity;
      double                 end_time;
      unsigned int           max_steps;
      /** Refuse a run predicted to need more steps; 0 = no check. */
      double          max_predicted_steps;
      TimeStepControl time_step_control;
      /** alpha in Eq. (122). */
      double cfl_number;
      /** Largest strain increment per step, Eqs. (119), (123). */
      double max_strain_increment;
      /** Time step (s) with fixed control. */
      double fixed_time_step;
      /** Body force per unit mass (m/s^2). */
      Tensor<1, dim> gravity;
      Damping        damping;
      /** c (1/s) of viscous damping. */
      double damping_coefficient;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace parameters
} // namespace gmpm

#endif
