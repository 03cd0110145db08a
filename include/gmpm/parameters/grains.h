#ifndef gmpm_parameters_grains_h
#define gmpm_parameters_grains_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    enum class GrainShape
    {
      disk,
      box
    };

    /** One subsection "Grains/Grain N". */
    template <int dim>
    struct Grain
    {
      GrainShape shape;
      /** Disk (ball in 3D) centre (m) and radius (m). */
      Point<dim> center;
      double     radius;
      /** Box corners (m). */
      Point<dim> lower_corner;
      Point<dim> upper_corner;
      /** Name of a material in "Materials". */
      std::string material;
      /** Initial velocity (m/s). */
      Tensor<1, dim> velocity;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm, const std::string &path);

      /** Whether the shape contains @p p (closed set). */
      bool
      contains(const Point<dim> &p) const;
      /** Axis-aligned bounding box of the shape. */
      std::pair<Point<dim>, Point<dim>>
      bounding_box() const;
      /** "disk at (x, y), radius r" or "box (x0, y0)..(x1, y1)". */
      std::string
      describe() const;
      /** Whether this shape and @p other have interior points in common. */
      bool
      overlaps(const Grain<dim> &other) const;
    };

    /** Subsection "Grains": the list of grains and how they are seeded. */
    template <int dim>
    struct Grains
    {
      /** k for a regular k x k (x k) sub-grid of seed points per cell. */
      unsigned int            points_per_cell;
      std::vector<Grain<dim>> grains;

      static void
      declare_parameters(ParameterHandler &prm, const unsigned int n_grains);
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace parameters
} // namespace gmpm

#endif
