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

    /**
     * Subsection "Geometry": the rectangular background grid of uniform Q1
     * cells (Section 3.1).
     */
    template <int dim>
    struct Geometry
    {
      Point<dim>                    lower_corner;
      Point<dim>                    upper_corner;
      std::array<unsigned int, dim> n_cells;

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
