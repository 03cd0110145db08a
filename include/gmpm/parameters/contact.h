#ifndef gmpm_parameters_contact_h
#define gmpm_parameters_contact_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    struct Materials;

    /** Where two grains (or a grain and a wall) are taken to touch. */
    enum class ContactDetection
    {
      /** At every node their footprints share, Eq. (49) (the paper). */
      shared_node,
      /**
       * At a shared node only if their material there is less than one
       * cell apart along the normal: the mass-weighted mean positions of
       * the grains' points in the node's support (against a wall: the
       * mean position and its mirror image in the wall).
       */
      gap
    };

    /** Subsection "Contact": grain-grain contact on the grid (Section 3.4). */
    struct Contact
    {
      /** Scale the contact correction by the volume fraction, Eq. (55). */
      bool volume_weighting;
      /**
       * Let V_f exceed 1 where the grains' points interpenetrate, so that
       * the correction overshoots and pushes them apart (Eq. (55) as the
       * paper states it); false limits V_f to 1.
       */
      bool overlap_repulsion;
      /**
       * tau_V in wave crossings of a cell, dx / c (-): 0 removes the
       * fraction V_f of the approach at every correction (Eq. (55) as the
       * paper applies it); > 0 removes the backward-Euler step of a
       * relaxation at the rate V_f / ((1 - V_f) tau_V) over the
       * correction's time, so that the leak through the contact does not
       * grow with the time step.
       */
      double volume_weighting_time;
      /** Where grains touch. */
      ContactDetection detection;
      /** Coulomb coefficient of pairs not listed (-). */
      double default_friction;
      /** Text of "Friction coefficients" until resolve() is called. */
      std::string friction_list;
      /** mu between material a and b, filled by resolve(). */
      std::vector<std::vector<double>> friction;
      /** sigma_bond of pairs not listed (Pa); 0 means no bond. */
      double default_bond_strength;
      /** Text of "Bond strengths" until resolve() is called. */
      std::string bond_strength_list;
      /** sigma_bond between material a and b (Pa), filled by resolve(). */
      std::vector<std::vector<double>> bond_strength;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);

      /**
       * Build the friction and bond tables; throws naming an unknown
       * material.
       */
      void
      resolve(const Materials &materials);

      /** Whether some pair of materials bonds (after resolve()). */
      bool
      bonding() const;
    };
  } // namespace parameters
} // namespace gmpm

#endif
