#ifndef gmpm_integrators_body_force_h
#define gmpm_integrators_body_force_h

#include <gmpm/parameters/time_integration.h>

#include <deal.II/base/tensor.h>

namespace gmpm
{
  using namespace dealii;

  /**
   * The nodal forces of Eqs. (41), (47) besides the internal force: gravity
   * m g and, if asked for, an artificial damping force (Time
   * integration/Damping) of the grid velocity.
   */
  template <int dim>
  struct BodyForce
  {
    explicit BodyForce(const parameters::TimeIntegration<dim> &time)
      : gravity(time.gravity)
      , damping(time.damping)
      , damping_coefficient(time.damping_coefficient)
    {}

    /**
     * The damping force on one component of a node of mass @p m whose
     * velocity is @p v: -c m v (viscous); 0 without damping.
     */
    double
    damping_force(const double m, const double v) const
    {
      return damping == parameters::Damping::viscous ?
               -damping_coefficient * m * v :
               0.;
    }

    Tensor<1, dim>      gravity;
    parameters::Damping damping;
    double              damping_coefficient;
  };
} // namespace gmpm

#endif
