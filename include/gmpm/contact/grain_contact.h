#ifndef gmpm_contact_grain_contact_h
#define gmpm_contact_grain_contact_h

#include <gmpm/contact/contact_ledger.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>
#include <gmpm/parameters/contact.h>

#include <memory>
#include <vector>

namespace gmpm
{
  /**
   * Contact between grains on the grid, Section 3.4. A node where two or
   * more grains have mass is a contact candidate. With the trial momenta
   * m_g v~_g (the solution with f = 0) and the centre-of-mass velocity
   * v~ = sum_g m_g v~_g / sum_g m_g, Eq. (50), grain g approaches when
   * n_g . (v~_g - v~) > 0, Eq. (49); the correction removes that normal
   * component, Eq. (51), and Coulomb friction removes tangential slip up to
   * mu times the normal correction, never reversing it, Eqs. (52)-(54).
   * With volume weighting the normal correction is scaled by the volume
   * fraction V_f of Eq. (55).
   *
   * Normals: n_g = -grad rho_g = sum_p m_p grad_pi, Eq. (48). For two grains
   * the pair normal is n_1 = (n_1 - n_2)/|n_1 - n_2| = -n_2, Eq. (10). Where
   * three or more grains share a node, each grain's normal is taken against
   * the sum of the others, n_g ~ n_g - sum_{h != g} n_h, and its friction
   * coefficient is that with the heaviest other grain; the net correction
   * is then removed in proportion to mass, so momentum is conserved exactly
   * at every node, Eq. (11).
   *
   * Everything is done on momenta (never dividing by a nodal mass), on the
   * nodes where grains meet only.
   */
  template <int dim>
  class GrainContact
  {
  public:
    using Grains = std::vector<std::unique_ptr<GrainField<dim>>>;

    GrainContact(const GridNodes<dim>            &grid_nodes,
                 const parameters::Contact       &parameters,
                 const std::vector<unsigned int> &grain_material);

    /**
     * Correct the locally owned entries of each grain's new_momentum()
     * (whose ghosts must be up to date, as must those of mass(),
     * mass_gradient() and point_volume()), phi = 1.
     */
    ContactLedger
    apply(Grains &grains);

  private:
    struct Entry
    {
      unsigned int node;
      unsigned int grain;
      unsigned int dof;
    };

    const GridNodes<dim>            &grid_nodes;
    const parameters::Contact       &parameters;
    const std::vector<unsigned int> &grain_material;
    /** Scratch: grains with mass per grid node (zero between calls). */
    std::vector<unsigned int> grains_at_node;
    std::vector<Entry>        entries;
  };
} // namespace gmpm

#endif
