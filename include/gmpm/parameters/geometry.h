#ifndef gmpm_parameters_geometry_h
#define gmpm_parameters_geometry_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <array>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** The shape functions that map between the points and the grid nodes. */
    enum class ShapeFunctions
    {
      /** The tensor product of linear b-splines on the Q1 cells, Eq. (14)
       *  (the paper's): 2^dim nodes per point. */
      linear,
      /** Uniform GIMP (Bardenhagen and Kober 2004): the linear functions
       *  averaged over the point's cubic domain of the seeding sub-cell's
       *  size, continuous gradients across cell faces, 3^dim nodes per
       *  point. */
      uniform_gimp
    };

    /**
     * Subsection "Geometry": the rectangular background grid of uniform Q1
     * cells (Section 3.1) and the shape functions on it.
     */
    template <int dim>
    struct Geometry
    {
      Point<dim>                    lower_corner;
      Point<dim>                    upper_corner;
      std::array<unsigned int, dim> n_cells;
      ShapeFunctions                shape_functions = ShapeFunctions::linear;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);

      /** Edge lengths of one cell (m). */
      Tensor<1, dim>
      cell_size() const;
    };
  } // namespace parameters
} // namespace gmpm

#endif
