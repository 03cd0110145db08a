#ifndef gmpm_parameters_boundary_h
#define gmpm_parameters_boundary_h

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    enum class BoundaryType
    {
      /** Rigid, frictionless, at rest: stops the normal approach of a grain
       *  and lets it leave freely, Eqs. (49)-(51). */
      wall,
      /** Nothing: material that crosses it leaves the run. */
      open
    };

    /**
     * Subsection "Boundary": one entry per side of the domain. Side 2d is the
     * lower and side 2d+1 the upper side in direction d, as the boundary ids
     * of GridGenerator::subdivided_hyper_rectangle with colorize = true.
     */
    template <int dim>
    struct Boundary
    {
      std::array<BoundaryType, 2 * dim> sides;
      /** Coulomb coefficient between grains and walls (-). */
      double wall_friction;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);

      /** "Left", "Right", "Bottom", "Top", "Front", "Back". */
      static std::string
      side_name(const unsigned int side);
    };
  } // namespace parameters
} // namespace gmpm

#endif
