#ifndef gmpm_parameters_boundary_h
#define gmpm_parameters_boundary_h

#include <gmpm/parameters/contact.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    enum class BoundaryType
    {
      /** Rigid wall with a prescribed velocity: stops the normal approach of
       *  a grain (with Coulomb friction) and lets it leave freely,
       *  Eqs. (49)-(54). */
      wall,
      /** Rigid no-slip wall: every grain node on it takes the wall's
       *  velocity (approaching or leaving, normal and tangential); the rest
       *  of the grain deforms freely. */
      clamped,
      /** Rigid wall that carries the grains touching it at the start as
       *  rigid bodies with its velocity (grains attached to the wall,
       *  Section 8.5); a wall for all others. */
      attached_wall,
      /** Nothing: material that crosses it leaves the run. */
      open,
      /** Joined to the opposite side (which is periodic too). */
      periodic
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
      /** Wall velocity of each side as 'v_x; v_y' functions of t (m/s). */
      std::array<std::string, 2 * dim> wall_velocity;
      /** Coulomb coefficient between grains and walls (-). */
      double wall_friction;
      /** Where a grain touches a wall. */
      ContactDetection wall_detection;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);

      /** Whether each direction is periodic. */
      std::array<bool, dim>
      periodic_directions() const;

      /** Whether side @p side stops material: a wall, clamped or attached
       *  wall (not open, not periodic). */
      bool
      is_wall(const unsigned int side) const;

      /** is_wall() of every side. */
      std::array<bool, 2 * dim>
      wall_sides() const;

      /** "Left", "Right", "Bottom", "Top", "Front", "Back". */
      static std::string
      side_name(const unsigned int side);
    };

    /**
     * The shifts that map a box of edge @p lengths onto its periodic images:
     * zero first, then every combination of -L_d, 0, +L_d over the
     * directions d with @p periodic[d].
     */
    template <int dim>
    std::vector<Tensor<1, dim>>
    periodic_shifts(const Tensor<1, dim>        &lengths,
                    const std::array<bool, dim> &periodic);
  } // namespace parameters
} // namespace gmpm

#endif
