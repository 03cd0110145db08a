#include <gmpm/grains/grain_geometry.h>
#include <gmpm/parameters/pattern_tools.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  template <int dim>
  bool
  GrainGeometry<dim>::contains(const Point<dim> &p) const
  {
    if (shape == GrainShape::disk)
      return p.distance_square(center) <= radius * radius;
    for (unsigned int d = 0; d < dim; ++d)
      if (p[d] < lower_corner[d] || p[d] > upper_corner[d])
        return false;
    return true;
  }


  template <int dim>
  std::pair<Point<dim>, Point<dim>>
  GrainGeometry<dim>::bounding_box() const
  {
    if (shape != GrainShape::disk)
      return {lower_corner, upper_corner};
    Point<dim> lo = center, hi = center;
    for (unsigned int d = 0; d < dim; ++d)
      {
        lo[d] -= radius;
        hi[d] += radius;
      }
    return {lo, hi};
  }


  namespace
  {
    template <int dim>
    std::string
    point_text(const Point<dim> &p)
    {
      std::string text = "(";
      for (unsigned int d = 0; d < dim; ++d)
        text += (d ? ", " : "") + parameters::to_text(p[d]);
      return text + ")";
    }


    /** Squared distance from @p p to the box [lo, hi]. */
    template <int dim>
    double
    distance_square_to_box(const Point<dim> &p,
                           const Point<dim> &lo,
                           const Point<dim> &hi)
    {
      double d2 = 0;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double excess = std::max({lo[d] - p[d], 0., p[d] - hi[d]});
          d2 += excess * excess;
        }
      return d2;
    }
  } // namespace


  template <int dim>
  std::string
  GrainGeometry<dim>::describe() const
  {
    if (shape == GrainShape::disk)
      return "disk at " + point_text(center) + ", radius " +
             parameters::to_text(radius);
    return std::string(shape == GrainShape::matrix ? "matrix in box " :
                                                     "box ") +
           point_text(lower_corner) + ".." + point_text(upper_corner);
  }


  template <int dim>
  GrainGeometry<dim>
  GrainGeometry<dim>::shifted(const Tensor<1, dim> &shift) const
  {
    GrainGeometry<dim> grain = *this;
    grain.center += shift;
    grain.lower_corner += shift;
    grain.upper_corner += shift;
    return grain;
  }


  template <int dim>
  bool
  GrainGeometry<dim>::overlaps(const GrainGeometry<dim> &other) const
  {
    const double tolerance =
      1e-9 * std::max(bounding_box().second.distance(bounding_box().first),
                      other.bounding_box().second.distance(
                        other.bounding_box().first));
    if ((shape == GrainShape::matrix) != (other.shape == GrainShape::matrix))
      return false;
    if (shape == GrainShape::disk && other.shape == GrainShape::disk)
      return center.distance(other.center) < radius + other.radius - tolerance;
    if (shape != GrainShape::disk && other.shape != GrainShape::disk)
      {
        for (unsigned int d = 0; d < dim; ++d)
          if (upper_corner[d] <= other.lower_corner[d] + tolerance ||
              other.upper_corner[d] <= lower_corner[d] + tolerance)
            return false;
        return true;
      }
    const GrainGeometry<dim> &disk =
      (shape == GrainShape::disk) ? *this : other;
    const GrainGeometry<dim> &box = (shape == GrainShape::disk) ? other : *this;
    return std::sqrt(distance_square_to_box(disk.center,
                                            box.lower_corner,
                                            box.upper_corner)) <
           disk.radius - tolerance;
  }



  template struct GrainGeometry<2>;
  template struct GrainGeometry<3>;
} // namespace gmpm
