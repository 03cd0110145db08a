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

    /** Subsection "Time integration" (Sections 3.3 and 8.1). */
    template <int dim>
    struct TimeIntegration
    {
      Integrator      integrator;
      double          end_time;
      unsigned int    max_steps;
      TimeStepControl time_step_control;
      /** alpha in Eq. (122). */
      double cfl_number;
      /** Largest strain increment per step, Eqs. (119), (123). */
      double max_strain_increment;
      /** Time step (s) with fixed control. */
      double fixed_time_step;
      /** Body force per unit mass (m/s^2). */
      Tensor<1, dim> gravity;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace parameters
} // namespace gmpm

#endif
