#ifndef gmpm_io_tensor_names_h
#define gmpm_io_tensor_names_h

#include <deal.II/base/symmetric_tensor.h>

#include <string>
#include <vector>

namespace gmpm
{
  /**
   * Output names @p prefix + "xx", "yy", "xy", ... of the independent
   * components of a symmetric dim x dim tensor, in deal.II's unrolled order
   * (the order PointProperties stores them in).
   */
  template <int dim>
  std::vector<std::string>
  symmetric_tensor_names(const std::string &prefix)
  {
    const char              *axis[] = {"x", "y", "z"};
    std::vector<std::string> names(
      dealii::SymmetricTensor<2, dim>::n_independent_components);
    for (unsigned int k = 0; k < names.size(); ++k)
      {
        const dealii::TableIndices<2> ij =
          dealii::SymmetricTensor<2, dim>::unrolled_to_component_indices(k);
        names[k] = prefix + axis[ij[0]] + axis[ij[1]];
      }
    return names;
  }
} // namespace gmpm

#endif
