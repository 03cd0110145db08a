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
                          vector_text<dim>("0"),
                          vector_pattern<dim>(),
                          "Lower left corner of the rectangular domain (m).");
        prm.declare_entry("Upper corner",
                          vector_text<dim>("1"),
                          vector_pattern<dim>(),
                          "Upper right corner of the rectangular domain (m).");
        prm.declare_entry(
          "Number of cells",
          vector_text<dim>("16"),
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
