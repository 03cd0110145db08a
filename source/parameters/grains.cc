#include <gmpm/parameters/grains.h>
#include <gmpm/parameters/pattern_tools.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  namespace parameters
  {
    template <int dim>
    void
    Grain<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Shape",
                        "disk",
                        Patterns::Selection("disk|box"),
                        "Shape of the grain: a disk (a ball in 3D) given by "
                        "Center and Radius, or an axis-aligned box given by "
                        "Lower corner and Upper corner.");
      prm.declare_entry("Center",
                        vector_text<dim>("0.5"),
                        vector_pattern<dim>(),
                        "Centre of a disk grain (m).");
      prm.declare_entry("Radius",
                        "0.1",
                        Patterns::Double(),
                        "Radius of a disk grain (m), > 0.");
      prm.declare_entry("Lower corner",
                        vector_text<dim>("0"),
                        vector_pattern<dim>(),
                        "Lower corner of a box grain (m).");
      prm.declare_entry("Upper corner",
                        vector_text<dim>("0"),
                        vector_pattern<dim>(),
                        "Upper corner of a box grain (m).");
      prm.declare_entry("Material",
                        "grain",
                        Patterns::Anything(),
                        "Name of the grain's material (Materials/Material "
                        "N/Name).");
      prm.declare_entry("Velocity",
                        vector_text<dim>("0"),
                        vector_pattern<dim>(),
                        "Initial velocity of the grain (m/s).");
    }


    template <int dim>
    void
    Grain<dim>::parse_parameters(ParameterHandler &prm, const std::string &path)
    {
      shape  = prm.get("Shape") == "disk" ? GrainShape::disk : GrainShape::box;
      center = get_point<dim>(prm, "Center");
      radius = prm.get_double("Radius");
      lower_corner = get_point<dim>(prm, "Lower corner");
      upper_corner = get_point<dim>(prm, "Upper corner");
      material     = prm.get("Material");
      velocity     = get_vector<dim>(prm, "Velocity");
      if (shape == GrainShape::disk)
        require(radius > 0,
                path + "/Radius",
                prm.get("Radius"),
                "the radius of a disk must be > 0 m.");
      else
        for (unsigned int d = 0; d < dim; ++d)
          require(upper_corner[d] > lower_corner[d],
                  path + "/Upper corner",
                  prm.get("Upper corner"),
                  "each coordinate must exceed that of the lower corner (" +
                    prm.get("Lower corner") + ").");
    }


    template <int dim>
    bool
    Grain<dim>::contains(const Point<dim> &p) const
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
    Grain<dim>::bounding_box() const
    {
      if (shape == GrainShape::box)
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
          text += (d ? ", " : "") + to_text(p[d]);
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
    Grain<dim>::describe() const
    {
      if (shape == GrainShape::disk)
        return "disk at " + point_text(center) + ", radius " + to_text(radius);
      return "box " + point_text(lower_corner) + ".." +
             point_text(upper_corner);
    }


    template <int dim>
    bool
    Grain<dim>::overlaps(const Grain<dim> &other) const
    {
      if (shape == GrainShape::disk && other.shape == GrainShape::disk)
        return center.distance(other.center) < radius + other.radius;
      if (shape == GrainShape::box && other.shape == GrainShape::box)
        {
          for (unsigned int d = 0; d < dim; ++d)
            if (upper_corner[d] <= other.lower_corner[d] ||
                other.upper_corner[d] <= lower_corner[d])
              return false;
          return true;
        }
      const Grain<dim> &disk = (shape == GrainShape::disk) ? *this : other;
      const Grain<dim> &box  = (shape == GrainShape::disk) ? other : *this;
      return distance_square_to_box(disk.center,
                                    box.lower_corner,
                                    box.upper_corner) <
             disk.radius * disk.radius;
    }


    template <int dim>
    void
    Grains<dim>::declare_parameters(ParameterHandler  &prm,
                                    const unsigned int n_grains)
    {
      prm.enter_subsection("Grains");
      {
        prm.declare_entry("Number of grains",
                          "1",
                          Patterns::Integer(1),
                          "How many subsections 'Grain 1', 'Grain 2', ... "
                          "follow.");
        prm.declare_entry("Points per cell",
                          "2",
                          Patterns::Integer(1),
                          "k: each grain is seeded with the points of a "
                          "regular k x k (x k) sub-grid of every cell that "
                          "fall inside its shape; m_p = rho V_p.");
        for (unsigned int g = 0; g < n_grains; ++g)
          {
            prm.enter_subsection("Grain " + std::to_string(g + 1));
            Grain<dim>::declare_parameters(prm);
            prm.leave_subsection();
          }
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    Grains<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Grains");
      {
        points_per_cell      = prm.get_integer("Points per cell");
        const unsigned int n = prm.get_integer("Number of grains");
        grains.resize(n);
        for (unsigned int g = 0; g < n; ++g)
          {
            const std::string section = "Grain " + std::to_string(g + 1);
            prm.enter_subsection(section);
            grains[g].parse_parameters(prm, "Grains/" + section);
            prm.leave_subsection();
          }
      }
      prm.leave_subsection();
    }


    template struct Grain<2>;
    template struct Grain<3>;
    template struct Grains<2>;
    template struct Grains<3>;
  } // namespace parameters
} // namespace gmpm
