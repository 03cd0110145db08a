// Q1 shape functions at random reference points: partition of unity,
// sum of gradients zero, and equality with deal.II's FE_Q(1) (2D and 3D).
//@ label debug

#include <gmpm/transfer/q1_shape.h>

#include <deal.II/fe/fe_q.h>

#include <random>

#include "tests.h"

template <int dim>
void
test()
{
  const FE_Q<dim>          fe(1);
  const gmpm::Q1Shape<dim> shape(fe); // throws if the closed form differs
  constexpr unsigned int   n = gmpm::Q1Shape<dim>::n_nodes;

  std::mt19937                           rng(42);
  std::uniform_real_distribution<double> uniform(0., 1.);
  double max_unity = 0, max_grad_sum = 0, max_value_error = 0,
         max_grad_error = 0;
  for (unsigned int trial = 0; trial < 1000; ++trial)
    {
      Point<dim> xi;
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = uniform(rng);
      double         values[n];
      Tensor<1, dim> grads[n];
      gmpm::Q1Shape<dim>::evaluate(xi, values, grads);
      double         sum = 0;
      Tensor<1, dim> grad_sum;
      for (unsigned int k = 0; k < n; ++k)
        {
          sum += values[k];
          grad_sum += grads[k];
          max_value_error =
            std::max(max_value_error,
                     std::abs(values[k] - fe.shape_value(k, xi)));
          max_grad_error =
            std::max(max_grad_error, (grads[k] - fe.shape_grad(k, xi)).norm());
        }
      max_unity    = std::max(max_unity, std::abs(sum - 1));
      max_grad_sum = std::max(max_grad_sum, grad_sum.norm());
    }
  deallog << dim << "D, 1000 random points:" << std::endl;
  deallog << "  |sum N - 1| < 1e-14: " << check(max_unity < 1e-14) << std::endl;
  deallog << "  |sum grad N| < 1e-14: " << check(max_grad_sum < 1e-14)
          << std::endl;
  deallog << "  N equals FE_Q(1) to 1e-15: " << check(max_value_error < 1e-15)
          << std::endl;
  deallog << "  grad N equals FE_Q(1) to 1e-14: "
          << check(max_grad_error < 1e-14) << std::endl;
}


int
main()
{
  initlog();
  test<2>();
  test<3>();
}
