#ifndef gmpm_transfer_gimp_shape_h
#define gmpm_transfer_gimp_shape_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace gmpm
{
  using namespace dealii;

  /**
   * The uniform GIMP shape functions (Bardenhagen and Kober, "The
   * generalized interpolation material point method", CMES 5, 2004): the
   * node's linear b-spline of Eq. (14) averaged over the point's domain,
   * a square (cube) of half-width l = lambda h around it that keeps its
   * size. In one direction, with r = (x_p - x_i) / h,
   *
   *   S(r) = 1 - (r^2 + lambda^2) / (2 lambda)       for |r| < lambda,
   *   S(r) = 1 - |r|                                 for lambda <= |r| <= 1 -
   * lambda, S(r) = (1 + lambda - |r|)^2 / (4 lambda)       for 1 - lambda < |r|
   * < 1 + lambda,
   *
   * and 0 beyond: a partition of unity that reproduces linear fields, with
   * a gradient continuous everywhere (the linear functions' jumps at the
   * faces are smoothed over 2 l). The functions in dim directions are
   * tensor products. A point touches 3 nodes per direction: those of its
   * cell and the next node on the side of the cell's half it lies in.
   */
  template <int dim>
  class UniformGimpShape
  {
  public:
    /** Nodes per point: 3^dim. */
    static constexpr unsigned int n_nodes = dim == 1 ? 3 : dim == 2 ? 9 : 27;

    /**
     * @p lambda = l / h, the point's half-width in cells: 1 / (2k) for
     * points seeded on a k x k sub-grid; 0 < lambda <= 1/2.
     */
    explicit UniformGimpShape(const double lambda);

    /**
     * At the position @p xi in [0, 1]^dim of a point in its cell: the
     * lattice offset @p first[d] (-1 or 0) of the first of its three nodes
     * in direction d from the cell's lowest node, and the values and
     * gradients with respect to xi of the 3^dim node functions, node k at
     * the offsets first + ((k / 3^d) % 3) in direction d.
     */
    void
    evaluate(const Point<dim> &xi,
             int              *first,
             double           *values,
             Tensor<1, dim>   *gradients) const;

    /** S and dS/dr in one direction at r = (x_p - x_i) / h. */
    void
    one_direction(const double r, double &value, double &derivative) const;

  private:
    const double lambda;
  };


  template <int dim>
  inline UniformGimpShape<dim>::UniformGimpShape(const double lambda)
    : lambda(lambda)
  {}


  template <int dim>
  inline void
  UniformGimpShape<dim>::one_direction(const double r,
                                       double      &value,
                                       double      &derivative) const
  {
    const double a    = std::abs(r);
    const double sign = r < 0 ? -1. : 1.;
    if (a < lambda)
      {
        value      = 1. - (r * r + lambda * lambda) / (2. * lambda);
        derivative = -r / lambda;
      }
    else if (a <= 1. - lambda)
      {
        value      = 1. - a;
        derivative = -sign;
      }
    else if (a < 1. + lambda)
      {
        const double b = 1. + lambda - a;
        value          = b * b / (4. * lambda);
        derivative     = -sign * b / (2. * lambda);
      }
    else
      {
        value      = 0.;
        derivative = 0.;
      }
  }


  template <int dim>
  inline void
  UniformGimpShape<dim>::evaluate(const Point<dim> &xi,
                                  int              *first,
                                  double           *values,
                                  Tensor<1, dim>   *gradients) const
  {
    double s[dim][3], ds[dim][3];
    for (unsigned int d = 0; d < dim; ++d)
      {
        first[d] = xi[d] < 0.5 ? -1 : 0;
        for (unsigned int a = 0; a < 3; ++a)
          one_direction(xi[d] - (first[d] + int(a)), s[d][a], ds[d][a]);
      }
    for (unsigned int k = 0; k < n_nodes; ++k)
      {
        unsigned int a[dim];
        for (unsigned int d = 0, q = k; d < dim; ++d, q /= 3)
          a[d] = q % 3;
        double value = 1.;
        for (unsigned int d = 0; d < dim; ++d)
          value *= s[d][a[d]];
        values[k] = value;
        for (unsigned int m = 0; m < dim; ++m)
          {
            double g = ds[m][a[m]];
            for (unsigned int d = 0; d < dim; ++d)
              if (d != m)
                g *= s[d][a[d]];
            gradients[k][m] = g;
          }
      }
  }
} // namespace gmpm

#endif
