#ifndef gmpm_parameters_grains_h
#define gmpm_parameters_grains_h

#include <gmpm/grains/grain_geometry.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** Most grains of a scene, listed or in a grain set. */
    constexpr unsigned int max_grains = 100000;

    /** One subsection "Grains/Grain N". */
    template <int dim>
    struct Grain : GrainGeometry<dim>
    {
      using GrainGeometry<dim>::shape;
      using GrainGeometry<dim>::center;
      using GrainGeometry<dim>::radius;
      using GrainGeometry<dim>::lower_corner;
      using GrainGeometry<dim>::upper_corner;

      /** Name of a material in "Materials". */
      std::string material;
      /** Initial velocity (m/s). */
      Tensor<1, dim> velocity;
      /**
       * Empty, or the initial velocity field (m/s): one function of the
       * position x, y (z) (m) per component separated by ';'; it replaces
       * 'Velocity'.
       */
      std::string velocity_function;
      /** The parsed velocity_function (null when it is empty). */
      std::shared_ptr<FunctionParser<dim>> velocity_field;

      /** The initial velocity of the grain's point at @p x (m/s). */
      Tensor<1, dim>
      initial_velocity(const Point<dim> &x) const;
      /**
       * Empty for a free grain; else 'v_x; v_y' functions of t (m/s): the
       * grain is a rigid body driven with that velocity (e.g. a piston).
       */
      std::string prescribed_velocity;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm, const std::string &path);
    };

    enum class GrainSetType
    {
      none,
      file,
      hexagonal_packing,
      random_packing
    };

    /**
     * Subsection "Grains/Grain set": disks added to the listed grains, read
     * from a CSV file or generated as a packing in a box.
     */
    template <int dim>
    struct GrainSet
    {
      GrainSetType type;
      std::string  file;
      Point<dim>   lower_corner;
      Point<dim>   upper_corner;
      /** Hexagonal packing: disk radius (m); columns along y, not rows. */
      double radius;
      bool   columns;
      bool   periodic_rows;
      /** Random packing: radius range (m), count, fill, seed. */
      double       min_radius;
      double       max_radius;
      unsigned int count;
      double       fill;
      unsigned int seed;
      /** Least distance between disks (m). */
      double         gap;
      std::string    material;
      Tensor<1, dim> velocity;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);

      /** The disks of the set, as grains. */
      std::vector<Grain<dim>>
      grains() const;
    };

    /** Subsection "Grains": the list of grains and how they are seeded. */
    template <int dim>
    struct Grains
    {
      /** k for a regular k x k (x k) sub-grid of seed points per cell. */
      unsigned int points_per_cell;
      /** The listed grains, then those of the grain set. */
      std::vector<Grain<dim>> grains;
      /** How many of grains are listed ('Grain N' subsections). */
      unsigned int  n_listed;
      GrainSet<dim> grain_set;

      static void
      declare_parameters(ParameterHandler &prm, const unsigned int n_grains);
      void
      parse_parameters(ParameterHandler &prm);

      /** "Grains/Grain N" or "Grains/Grain set, disk M" of grain @p g. */
      std::string
      path(const unsigned int g) const;
    };
  } // namespace parameters
} // namespace gmpm

#endif
