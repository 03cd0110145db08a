#ifndef gmpm_particles_point_properties_h
#define gmpm_particles_point_properties_h

#include <deal.II/base/array_view.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * Layout of the properties each material point carries in the
   * ParticleHandler's property pool (Section 3.1: x_p is the particle
   * location, the rest is here). Symmetric tensors are stored in deal.II's
   * unrolled order (xx, yy, xy in 2D; xx, yy, zz, xy, xz, yz in 3D).
   *
   * | offset   | size  | quantity                                  |
   * |----------|-------|-------------------------------------------|
   * | grain    | 1     | grain index g (stored as a double)        |
   * | mass     | 1     | m_p (kg; kg/m in 2D)                      |
   * | volume   | 1     | V_p (m^3; m^2 in 2D), Eq. (44)            |
   * | velocity | dim   | v_p (m/s), Eq. (43)                       |
   * | stress   | n_sym | sigma_p (Pa), Eq. (45)                    |
   * | strain   | n_sym | e_p, total small strain, Eqs. (46), (78)  |
   * | state    | n_s   | the material model's internal state       |
   *
   * n_s is the largest MaterialModel::n_state_variables() of the run's
   * materials: zero when every material is elastic.
   */
  template <int dim>
  struct PointProperties
  {
    static constexpr unsigned int n_sym =
      SymmetricTensor<2, dim>::n_independent_components;

    static constexpr unsigned int grain    = 0;
    static constexpr unsigned int mass     = 1;
    static constexpr unsigned int volume   = 2;
    static constexpr unsigned int velocity = 3;
    static constexpr unsigned int stress   = velocity + dim;
    static constexpr unsigned int strain   = stress + n_sym;
    static constexpr unsigned int state    = strain + n_sym;

    /** Properties per point with @p n_state state variables. */
    static constexpr unsigned int
    n_properties(const unsigned int n_state)
    {
      return state + n_state;
    }

    static Tensor<1, dim>
    get_velocity(const double *properties);
    static void
    set_velocity(double *properties, const Tensor<1, dim> &v);

    /** Read the symmetric tensor stored at @p properties + @p offset. */
    static SymmetricTensor<2, dim>
    get_tensor(const double *properties, const unsigned int offset);
    static void
    set_tensor(double                        *properties,
               const unsigned int             offset,
               const SymmetricTensor<2, dim> &t);

    /** The first @p n_state material state variables of a point. */
    static ArrayView<const double>
    get_state(const double *properties, const unsigned int n_state);
  };


  template <int dim>
  inline Tensor<1, dim>
  PointProperties<dim>::get_velocity(const double *properties)
  {
    Tensor<1, dim> v;
    for (unsigned int d = 0; d < dim; ++d)
      v[d] = properties[velocity + d];
    return v;
  }


  template <int dim>
  inline void
  PointProperties<dim>::set_velocity(double               *properties,
                                     const Tensor<1, dim> &v)
  {
    for (unsigned int d = 0; d < dim; ++d)
      properties[velocity + d] = v[d];
  }


  template <int dim>
  inline SymmetricTensor<2, dim>
  PointProperties<dim>::get_tensor(const double      *properties,
                                   const unsigned int offset)
  {
    SymmetricTensor<2, dim> t;
    for (unsigned int k = 0; k < n_sym; ++k)
      t.access_raw_entry(k) = properties[offset + k];
    return t;
  }


  template <int dim>
  inline void
  PointProperties<dim>::set_tensor(double                        *properties,
                                   const unsigned int             offset,
                                   const SymmetricTensor<2, dim> &t)
  {
    for (unsigned int k = 0; k < n_sym; ++k)
      properties[offset + k] = t.access_raw_entry(k);
  }


  template <int dim>
  inline ArrayView<const double>
  PointProperties<dim>::get_state(const double      *properties,
                                  const unsigned int n_state)
  {
    return make_array_view(properties + state, properties + state + n_state);
  }
} // namespace gmpm

#endif
