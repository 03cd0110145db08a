#ifndef gmpm_grains_grain_geometry_h
#define gmpm_grains_grain_geometry_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <utility>

namespace gmpm
{
  using namespace dealii;

  enum class GrainShape
  {
    disk,
    box,
    /** A box minus every other grain: a binder between the grains. */
    matrix
  };

  /** The initial shape of a grain and the predicates seeding and input
   *  checks ask of it. */
  template <int dim>
  struct GrainGeometry
  {
    GrainShape shape;
    /** Disk (ball in 3D) centre (m) and radius (m). */
    Point<dim> center;
    double     radius;
    /** Box corners (m). */
    Point<dim> lower_corner;
    Point<dim> upper_corner;

    /**
     * Whether the shape contains @p p (closed set); for a matrix, whether
     * its box does (seeding gives points inside other grains to those).
     */
    bool
    contains(const Point<dim> &p) const;
    /** Axis-aligned bounding box of the shape. */
    std::pair<Point<dim>, Point<dim>>
    bounding_box() const;
    /** "disk at (x, y), radius r" or "box (x0, y0)..(x1, y1)". */
    std::string
    describe() const;
    /** This shape moved by @p shift. */
    GrainGeometry<dim>
    shifted(const Tensor<1, dim> &shift) const;
    /**
     * Whether this shape and @p other have interior points in common; a
     * matrix overlaps only another matrix. Touching shapes (e.g. a stacked
     * column of disks) do not overlap: overlaps are measured with a
     * relative tolerance of 1e-9.
     */
    bool
    overlaps(const GrainGeometry<dim> &other) const;
  };
} // namespace gmpm

#endif
