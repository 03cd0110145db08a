#ifndef gmpm_contact_walls_h
#define gmpm_contact_walls_h

#include <gmpm/contact/contact_ledger.h>
#include <gmpm/fields/grain_field.h>

namespace gmpm
{
  /**
   * Rigid walls on the sides of the domain, treated as the contact of a
   * grain with a body of prescribed velocity (Section 2: "imposed strain
   * boundary conditions are imposed through the contact force by specifying
   * v on the boundary"). At a wall node the grain's outward normal is the
   * wall's outward normal n; the grain approaches the wall when
   * n . (v_g - v_wall) > 0, Eq. (49), and the correction (51) removes that
   * normal component; Coulomb friction with the wall removes tangential slip
   * up to mu times the normal correction, Eqs. (52)-(54). A grain leaving
   * the wall is untouched.
   *
   * The correction acts on the nodal momentum m_gi v_gi, never dividing by
   * the nodal mass, so nodes of tiny mass at grain edges are harmless.
   */
  template <int dim>
  class Walls
  {
  public:
    /** Walls at rest with friction coefficient @p friction (-). */
    explicit Walls(const double friction);

    /**
     * Apply Eqs. (49)-(54) with phi = 1 to the trial momentum @p momentum
     * of @p grain (locally owned wall DoFs). The ledger counts the wall
     * nodes corrected and the work of the friction.
     */
    ContactLedger
    apply(const GrainField<dim>                      &grain,
          LinearAlgebra::distributed::Vector<double> &momentum) const;

  private:
    const double friction;
  };
} // namespace gmpm

#endif
