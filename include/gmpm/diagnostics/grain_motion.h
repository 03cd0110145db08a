#ifndef gmpm_diagnostics_grain_motion_h
#define gmpm_diagnostics_grain_motion_h

#include <gmpm/particles/material_points.h>

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace gmpm
{
  /**
   * The rigid-body measures of one grain, from its material points: mass
   * M = sum_p m_p, centre of mass x_c = sum_p m_p x_p / M, momentum
   * P = sum_p m_p v_p, angular momentum about the centre of mass
   * L = sum_p m_p (x_p - x_c) x v_p and I = sum_p m_p |x_p - x_c|^2: in
   * 2D the moment of inertia about the axis through x_c normal to the
   * plane (so L / I is the mean angular velocity), in 3D the polar moment;
   * the volume V = sum_p V_p and the volume-averaged stress
   * sum_p V_p sigma_p / V, whose negative trace over dim is the grain's
   * mean pressure (in 2D of the in-plane stress).
   * Positions are the wrapped ones: for a grain that straddles a periodic side,
   * x_c and L are not those of the grain.
   */
  template <int dim>
  struct GrainMotion
  {
    static constexpr unsigned int n_angular = dim == 2 ? 1 : 3;

    double               mass = 0;
    Point<dim>           centre_of_mass;
    Tensor<1, dim>       momentum;
    Tensor<1, n_angular> angular_momentum;
    double               moment_of_inertia = 0;
    double               volume            = 0;
    /** sum_p V_p sigma_p / V (Pa). */
    SymmetricTensor<2, dim> mean_stress;

    /** Centre-of-mass velocity P / M (m/s). */
    Tensor<1, dim>
    velocity() const;
  };


  /**
   * The motion of each of @p n_grains grains, summed over ranks
   * (collective); the same on every rank.
   */
  template <int dim>
  std::vector<GrainMotion<dim>>
  measure_grain_motion(const MaterialPoints<dim> &points,
                       const unsigned int         n_grains);
} // namespace gmpm

#endif
