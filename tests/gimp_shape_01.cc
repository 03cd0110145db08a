// uGIMP shape functions (Geometry/Shape functions = uGIMP) at random
// reference points, for the point sizes of 1, 2 and 4 points per cell:
// partition of unity, gradients summing to zero, linear fields reproduced,
// gradients equal to central differences of the values, the values and
// gradients continuous where a point changes its node set (the middle of
// the cell) and where it crosses a cell face (the same nodes seen from the
// next cell), and equal to the linear functions away from the faces'
// neighbourhood (2D and 3D).
//@ label debug

#include <gmpm/transfer/gimp_shape.h>
#include <gmpm/transfer/q1_shape.h>

#include <array>
#include <map>
#include <random>

#include "tests.h"

namespace
{
  /** The node values (and gradients) of a point at @p x, in cells of unit
   *  size, by the node's integer coordinates. */
  template <int dim>
  std::map<std::array<int, dim>, std::pair<double, Tensor<1, dim>>>
  by_node(const gmpm::UniformGimpShape<dim> &shape, const Point<dim> &x)
  {
    constexpr unsigned int n = gmpm::UniformGimpShape<dim>::n_nodes;
    std::array<int, dim>   cell;
    Point<dim>             xi;
    for (unsigned int d = 0; d < dim; ++d)
      {
        cell[d] = int(std::floor(x[d]));
        xi[d]   = x[d] - cell[d];
      }
    int            first[dim];
    double         values[n];
    Tensor<1, dim> grads[n];
    shape.evaluate(xi, first, values, grads);
    std::map<std::array<int, dim>, std::pair<double, Tensor<1, dim>>> nodes;
    for (unsigned int k = 0; k < n; ++k)
      {
        std::array<int, dim> node;
        for (unsigned int d = 0, q = k; d < dim; ++d, q /= 3)
          node[d] = cell[d] + first[d] + int(q % 3);
        nodes[node] = {values[k], grads[k]};
      }
    return nodes;
  }


  /** Largest difference of values (and gradients) between two node maps,
   *  a node missing from one counting as zero there. */
  template <int dim>
  std::pair<double, double>
  difference(
    const std::map<std::array<int, dim>, std::pair<double, Tensor<1, dim>>> &a,
    const std::map<std::array<int, dim>, std::pair<double, Tensor<1, dim>>> &b)
  {
    double value = 0, gradient = 0;
    for (const auto &[node, v] : a)
      {
        const auto           other = b.find(node);
        const double         w = other == b.end() ? 0. : other->second.first;
        const Tensor<1, dim> g =
          other == b.end() ? Tensor<1, dim>() : other->second.second;
        value    = std::max(value, std::abs(v.first - w));
        gradient = std::max(gradient, (v.second - g).norm());
      }
    for (const auto &[node, v] : b)
      if (a.find(node) == a.end())
        {
          value    = std::max(value, std::abs(v.first));
          gradient = std::max(gradient, v.second.norm());
        }
    return {value, gradient};
  }
} // namespace


template <int dim>
void
test(const unsigned int points_per_cell)
{
  const double                           lambda = 0.5 / points_per_cell;
  const gmpm::UniformGimpShape<dim>      shape(lambda);
  std::mt19937                           rng(7 + points_per_cell);
  std::uniform_real_distribution<double> uniform(0., 1.);

  double unity = 0, grad_sum = 0, linear = 0, linear_grad = 0, fd = 0,
         middle = 0, middle_grad = 0, face = 0, face_grad = 0, inner = 0;
  for (unsigned int trial = 0; trial < 1000; ++trial)
    {
      Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = 5 + uniform(rng);
      const auto     nodes = by_node<dim>(shape, x);
      double         sum   = 0;
      Tensor<1, dim> gsum, xsum_error;
      Tensor<2, dim> grad_x;
      for (const auto &[node, v] : nodes)
        {
          sum += v.first;
          gsum += v.second;
          for (unsigned int d = 0; d < dim; ++d)
            {
              xsum_error[d] += v.first * node[d];
              grad_x[d] += node[d] * v.second;
            }
        }
      unity    = std::max(unity, std::abs(sum - 1));
      grad_sum = std::max(grad_sum, gsum.norm());
      linear   = std::max(linear, (xsum_error - Tensor<1, dim>(x)).norm());
      linear_grad =
        std::max(linear_grad, (grad_x - unit_symmetric_tensor<dim>()).norm());

      // Central differences of the values.
      const double step = 1e-6;
      for (unsigned int d = 0; d < dim; ++d)
        {
          Point<dim> plus = x, minus = x;
          plus[d] += step;
          minus[d] -= step;
          const auto up = by_node<dim>(shape, plus);
          const auto dn = by_node<dim>(shape, minus);
          for (const auto &[node, v] : nodes)
            {
              const double vu = up.count(node) ? up.at(node).first : 0.;
              const double vd = dn.count(node) ? dn.at(node).first : 0.;
              fd = std::max(fd, std::abs((vu - vd) / (2 * step) - v.second[d]));
            }
        }

      // Across the middle of the cell (the node set changes) and across a
      // face (the cell changes), direction 0.
      const double eps = 1e-12;
      Point<dim>   a = x, b = x;
      a[0] = 5.5 - eps;
      b[0] = 5.5 + eps;
      auto [dv, dg] =
        difference<dim>(by_node<dim>(shape, a), by_node<dim>(shape, b));
      middle      = std::max(middle, dv);
      middle_grad = std::max(middle_grad, dg);
      a[0]        = 6 - eps;
      b[0]        = 6 + eps;
      std::tie(dv, dg) =
        difference<dim>(by_node<dim>(shape, a), by_node<dim>(shape, b));
      face      = std::max(face, dv);
      face_grad = std::max(face_grad, dg);

      // Farther than lambda from every face of the cell the functions are
      // the cell's linear ones (Eq. (14)).
      bool away = true;
      for (unsigned int d = 0; d < dim; ++d)
        away = away && x[d] - 5 > lambda && 6 - x[d] > lambda;
      if (away)
        {
          Point<dim> xi;
          for (unsigned int d = 0; d < dim; ++d)
            xi[d] = x[d] - 5;
          double         q1[gmpm::Q1Shape<dim>::n_nodes];
          Tensor<1, dim> q1_grad[gmpm::Q1Shape<dim>::n_nodes];
          gmpm::Q1Shape<dim>::evaluate(xi, q1, q1_grad);
          for (unsigned int k = 0; k < gmpm::Q1Shape<dim>::n_nodes; ++k)
            {
              std::array<int, dim> node;
              for (unsigned int d = 0; d < dim; ++d)
                node[d] = 5 + ((k >> d) & 1);
              inner = std::max(inner, std::abs(nodes.at(node).first - q1[k]));
              inner =
                std::max(inner, (nodes.at(node).second - q1_grad[k]).norm());
            }
        }
    }
  deallog << dim << "D, " << points_per_cell
          << " points per cell (lambda = " << lambda
          << "), 1000 random points:" << std::endl;
  deallog << "  |sum S - 1| < 1e-14: " << check(unity < 1e-14) << std::endl;
  deallog << "  |sum grad S| < 1e-13: " << check(grad_sum < 1e-13) << std::endl;
  deallog << "  sum S x_i = x_p to 1e-13: " << check(linear < 1e-13)
          << std::endl;
  deallog << "  sum x_i grad S = I to 1e-13: " << check(linear_grad < 1e-13)
          << std::endl;
  deallog << "  grad S equals central differences to 1e-8: " << check(fd < 1e-8)
          << std::endl;
  // Over 2e-12 the gradient changes by at most 2e-12 / lambda.
  deallog << "  continuous where the node set changes (1e-10): "
          << check(middle < 1e-10 && middle_grad < 1e-10) << std::endl;
  deallog << "  continuous across a cell face, gradient too (1e-10): "
          << check(face < 1e-10 && face_grad < 1e-10) << std::endl;
  deallog << "  linear (Eq. (14)) away from the faces (1e-14): "
          << check(inner < 1e-14) << std::endl;
}


int
main()
{
  initlog();
  for (const unsigned int k : {1u, 2u, 4u})
    {
      test<2>(k);
      test<3>(k);
    }

  // The linear functions' gradient jumps at a face; uGIMP's does not.
  const gmpm::UniformGimpShape<1> shape(0.25);
  double                          value, left, right;
  shape.one_direction(1 - 1e-9, value, left);
  shape.one_direction(1 + 1e-9, value, right);
  deallog << "1D, lambda = 1/4: dS/dr at |r| = 1 from both sides " << left
          << ", " << right << " (linear: -1 and 0)" << std::endl;
}
