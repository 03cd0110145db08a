#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/particles/point_properties.h>

#include <deal.II/base/mpi.h>

namespace gmpm
{
  template <int dim>
  Tensor<1, dim>
  GrainMotion<dim>::velocity() const
  {
    return mass > 0 ? momentum / mass : Tensor<1, dim>();
  }


  template <int dim>
  std::vector<GrainMotion<dim>>
  measure_grain_motion(const MaterialPoints<dim> &points,
                       const unsigned int         n_grains)
  {
    using PP                         = PointProperties<dim>;
    constexpr unsigned int n_angular = GrainMotion<dim>::n_angular;
    constexpr unsigned int n_sym     = PP::n_sym;
    // Per grain: M, sum m x, P, sum m x x v, sum m |x|^2, V, sum V sigma;
    // one reduction.
    constexpr unsigned int n_sums = 3 + 2 * dim + n_angular + n_sym;
    std::vector<double>    sums(n_grains * n_sums, 0.);
    for (const auto &particle : points.handler())
      {
        const double        *q = particle.get_properties().data();
        const unsigned int   g = static_cast<unsigned int>(q[PP::grain]);
        const double         m = q[PP::mass];
        const Point<dim>     x = particle.get_location();
        const Tensor<1, dim> v = PP::get_velocity(q);
        double              *s = sums.data() + g * n_sums;
        s[0] += m;
        for (unsigned int d = 0; d < dim; ++d)
          {
            s[1 + d] += m * x[d];
            s[1 + dim + d] += m * v[d];
          }
        if constexpr (dim == 2)
          s[1 + 2 * dim] += m * (x[0] * v[1] - x[1] * v[0]);
        else
          {
            const Tensor<1, dim> l = m * cross_product_3d(Tensor<1, dim>(x), v);
            for (unsigned int d = 0; d < dim; ++d)
              s[1 + 2 * dim + d] += l[d];
          }
        s[1 + 2 * dim + n_angular] += m * x.norm_square();
        const double V = q[PP::volume];
        s[2 + 2 * dim + n_angular] += V;
        for (unsigned int k = 0; k < n_sym; ++k)
          s[3 + 2 * dim + n_angular + k] += V * q[PP::stress + k];
      }
    Utilities::MPI::sum(sums, points.communicator(), sums);

    std::vector<GrainMotion<dim>> motion(n_grains);
    for (unsigned int g = 0; g < n_grains; ++g)
      {
        const double     *s = sums.data() + g * n_sums;
        GrainMotion<dim> &m = motion[g];
        m.mass              = s[0];
        if (m.mass == 0)
          continue;
        for (unsigned int d = 0; d < dim; ++d)
          {
            m.centre_of_mass[d] = s[1 + d] / m.mass;
            m.momentum[d]       = s[1 + dim + d];
          }
        // Parallel-axis theorem: about x_c, L = sum m x x v - x_c x P and
        // I = sum m |x|^2 - M |x_c|^2.
        const Tensor<1, dim> x_c(m.centre_of_mass);
        if constexpr (dim == 2)
          m.angular_momentum[0] =
            s[1 + 2 * dim] - (x_c[0] * m.momentum[1] - x_c[1] * m.momentum[0]);
        else
          {
            const Tensor<1, dim> l = cross_product_3d(x_c, m.momentum);
            for (unsigned int d = 0; d < dim; ++d)
              m.angular_momentum[d] = s[1 + 2 * dim + d] - l[d];
          }
        m.moment_of_inertia =
          s[1 + 2 * dim + n_angular] - m.mass * x_c.norm_square();
        m.volume = s[2 + 2 * dim + n_angular];
        if (m.volume > 0)
          for (unsigned int k = 0; k < n_sym; ++k)
            m.mean_stress.access_raw_entry(k) =
              s[3 + 2 * dim + n_angular + k] / m.volume;
      }
    return motion;
  }


  template struct GrainMotion<2>;
  template struct GrainMotion<3>;
  template std::vector<GrainMotion<2>>
  measure_grain_motion<2>(const MaterialPoints<2> &, const unsigned int);
  template std::vector<GrainMotion<3>>
  measure_grain_motion<3>(const MaterialPoints<3> &, const unsigned int);
} // namespace gmpm
