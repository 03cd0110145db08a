#include <gmpm/parameters/geometry.h>
#include <gmpm/parameters/pattern_tools.h>

#include <deal.II/base/utilities.h>

namespace gmpm
{
  namespace parameters
  {
    template <int dim>
    void
    Geometry<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        prm.declare_entry("Lower corner",
                          zero_vector_text<dim>(),
                          vector_pattern<dim>(),
                          "Lower left corner of the rectangular domain (m).");
        std::string ones = "1";
        for (unsigned int d = 1; d < dim; ++d)
          ones += ", 1";
        prm.declare_entry("Upper corner",
                          ones,
                          vector_pattern<dim>(),
                          "Upper right corner of the rectangular domain (m).");
        std::string cells = "16";
        for (unsigned int d = 1; d < dim; ++d)
          cells += ", 16";
        prm.declare_entry(
          "Number of cells",
          cells,
          Patterns::List(Patterns::Integer(1), dim, dim, ","),
          "Number of uniform Q1 cells in each coordinate direction.");
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    Geometry<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        lower_corner                 = get_point<dim>(prm, "Lower corner");
        upper_corner                 = get_point<dim>(prm, "Upper corner");
        const std::vector<int> cells = Utilities::string_to_int(
          Utilities::split_string_list(prm.get("Number of cells"), ','));
        for (unsigned int d = 0; d < dim; ++d)
          {
            n_cells[d] = cells[d];
            require(upper_corner[d] > lower_corner[d],
                    "Geometry/Upper corner",
                    prm.get("Upper corner"),
                    "each coordinate must exceed that of the lower corner (" +
                      prm.get("Lower corner") + ").");
          }
      }
      prm.leave_subsection();
    }


    template <int dim>
    Tensor<1, dim>
    Geometry<dim>::cell_size() const
    {
      Tensor<1, dim> h;
      for (unsigned int d = 0; d < dim; ++d)
        h[d] = (upper_corner[d] - lower_corner[d]) / n_cells[d];
      return h;
    }


    template struct Geometry<2>;
    template struct Geometry<3>;
  } // namespace parameters
} // namespace gmpm
