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
        prm.declare_entry(
          "Shape functions",
          "linear",
          Patterns::Selection("linear|uGIMP"),
          "linear: the Q1 functions of the cells, Eq. (14), the paper's; "
          "a point's force jumps to other nodes when it crosses a cell face. "
          "uGIMP: uniform generalized interpolation (Bardenhagen and Kober "
          "2004), the linear functions averaged over a square (cube) of "
          "the point's seeding size h / k ('Grains/Points per cell' k) "
          "around it: continuous gradients, no jump at a face, 3 nodes per "
          "direction per point (about twice the work per point, a wider "
          "footprint and contact zone, and for the implicit solver 25 "
          "instead of 9 probing colours per component in 2D, 125 instead "
          "of 27 in 3D). Not with periodic sides.");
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
        shape_functions              = prm.get("Shape functions") == "uGIMP" ?
                                         ShapeFunctions::uniform_gimp :
                                         ShapeFunctions::linear;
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
