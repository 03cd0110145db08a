#ifndef gmpm_transfer_q1_shape_h
#define gmpm_transfer_q1_shape_h

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/fe/fe.h>

namespace gmpm
{
  using namespace dealii;

  /**
   * Values and reference-cell gradients of the Q1 shape functions at a
   * reference point: the tensor product of linear b-splines, Eq. (14),
   * numbered as deal.II's FE_Q(1) numbers its vertices. The constructor
   * checks the closed form against the deal.II element it is given, so the
   * per-particle cache uses exactly that element's functions at the cost of
   * 2^dim products instead of 2 * 2^dim virtual calls.
   */
  template <int dim>
  class Q1Shape
  {
  public:
    static constexpr unsigned int n_nodes =
      GeometryInfo<dim>::vertices_per_cell;

    /** @p fe must be a scalar FE_Q(1); throws if the closed form differs. */
    explicit Q1Shape(const FiniteElement<dim> &fe);

    /** N_k(xi) and dN_k/dxi for k = 0..2^dim - 1. */
    static void
    evaluate(const Point<dim> &xi, double *values, Tensor<1, dim> *gradients);
  };


  template <int dim>
  inline void
  Q1Shape<dim>::evaluate(const Point<dim> &xi,
                         double           *values,
                         Tensor<1, dim>   *gradients)
  {
    // Linear b-spline s(xi) in each direction, Eq. (14): 1 - xi or xi.
    double factor[dim][2];
    for (unsigned int d = 0; d < dim; ++d)
      {
        factor[d][0] = 1. - xi[d];
        factor[d][1] = xi[d];
      }
    for (unsigned int k = 0; k < n_nodes; ++k)
      {
        double value = 1.;
        for (unsigned int d = 0; d < dim; ++d)
          value *= factor[d][(k >> d) & 1];
        values[k] = value;
        for (unsigned int m = 0; m < dim; ++m)
          {
            double g = ((k >> m) & 1) ? 1. : -1.;
            for (unsigned int d = 0; d < dim; ++d)
              if (d != m)
                g *= factor[d][(k >> d) & 1];
            gradients[k][m] = g;
          }
      }
  }
} // namespace gmpm

#endif
