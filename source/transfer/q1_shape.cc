#include <gmpm/transfer/q1_shape.h>

#include <cmath>

namespace gmpm
{
  template <int dim>
  Q1Shape<dim>::Q1Shape(const FiniteElement<dim> &fe)
  {
    AssertThrow(fe.n_components() == 1 && fe.n_dofs_per_cell() == n_nodes &&
                  fe.degree == 1,
                ExcMessage("Q1Shape needs a scalar FE_Q(1)."));
    double         values[n_nodes];
    Tensor<1, dim> gradients[n_nodes];
    for (unsigned int trial = 0; trial < 3; ++trial)
      {
        Point<dim> xi;
        for (unsigned int d = 0; d < dim; ++d)
          xi[d] = 0.1 + 0.37 * trial + 0.11 * d;
        evaluate(xi, values, gradients);
        for (unsigned int k = 0; k < n_nodes; ++k)
          AssertThrow(std::abs(values[k] - fe.shape_value(k, xi)) < 1e-14 &&
                        (gradients[k] - fe.shape_grad(k, xi)).norm() < 1e-14,
                      ExcMessage("Q1Shape differs from the FE_Q(1) of "
                                 "deal.II: vertex numbering changed?"));
      }
  }


  template class Q1Shape<2>;
  template class Q1Shape<3>;
} // namespace gmpm
