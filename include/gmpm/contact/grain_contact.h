#ifndef gmpm_contact_grain_contact_h
#define gmpm_contact_grain_contact_h

#include <gmpm/contact/contact_decisions.h>
#include <gmpm/contact/contact_ledger.h>
#include <gmpm/contact/prescribed_motion.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>
#include <gmpm/parameters/contact.h>

#include <boost/serialization/set.hpp>
#include <boost/serialization/utility.hpp>
#include <memory>
#include <set>
#include <utility>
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
   * fraction V_f of Eq. (55), or, with a relaxation time tau_V, by the
   * backward-Euler step over the correction's time s of a relaxation of
   * the approach at the rate V_f / ((1 - V_f) tau_V), which removes
   * V_f s / ((1 - V_f) tau_V + V_f s) of it: the part that passes per unit
   * time then does not depend on the time step.
   *
   * Normals: n_g = -grad rho_g = sum_p m_p grad_pi, Eq. (48). For two grains
   * the pair normal is n_1 = (n_1 - n_2)/|n_1 - n_2| = -n_2, Eq. (10). Where
   * three or more grains share a node, each grain's normal is taken against
   * the sum of the others, n_g ~ n_g - sum_{h != g} n_h, and its friction
   * coefficient is that with the heaviest other grain; the net correction
   * is then removed in proportion to mass, so momentum is conserved exactly
   * at every node, Eq. (11).
   *
   * A driven grain (PrescribedMotion) acts as an infinitely heavy body: at
   * a node it shares, its prescribed velocity replaces the centre-of-mass
   * velocity, only the other grains are corrected, and the reaction goes
   * to the driver (momentum is then not conserved: the driver is an
   * external load).
   *
   * Bonds: grains of a pair of materials with a bond strength that share
   * a node at the start are bonded. At a node shared with a grain it is
   * bonded to, a grain takes the centre-of-mass velocity (no relative
   * motion), unless its normal traction n.sigma_g.n there, with sigma_g the
   * mass-weighted nodal stress of the grain, reaches sigma_bond, Eq. (12):
   * the pair then debonds for good (on every rank, at the end of the step).
   *
   * Everything is done on momenta (never dividing by a nodal mass), on the
   * nodes where grains meet only.
   */
  template <int dim>
  class GrainContact
  {
  public:
    using Grains = std::vector<std::unique_ptr<GrainField<dim>>>;

    /** @p cell_crossing_time is dx / c (s), the unit of the parameter
     *  'Volume weighting time'. */
    GrainContact(const GridNodes<dim>            &grid_nodes,
                 const parameters::Contact       &parameters,
                 const std::vector<unsigned int> &grain_material,
                 const PrescribedMotion<dim>     &prescribed_motion,
                 const double                     cell_crossing_time);

    /** What an apply() call is for. */
    enum class Evaluation
    {
      /** The correction of a step (explicit, or implicit at the solution):
       *  failed bonds break. */
      final,
      /**
       * The start velocity v^0 of an explicit step, before the stress
       * update: bonds hold (their strength is checked by the final
       * correction of the step) and none breaks.
       */
      start,
      /** A trial state of the implicit solve: no bond breaks. */
      trial,
      /** As trial, and record the centre-of-mass velocity of every contact
       *  node for the frozen evaluations that follow. */
      trial_and_freeze,
      /**
       * The contact force f~ of the simplified residual, Eq. (114): the
       * recorded centre-of-mass velocities, and each grain corrected on its
       * own (no momentum exchange at the node), so that grains decouple.
       */
      frozen
    };

    /**
     * Correct the locally owned entries of each grain's new_momentum()
     * (whose ghosts must be up to date, as must those of mass(),
     * mass_gradient() and point_volume()): phi = 1 for the explicit step,
     * phi = theta when new_momentum() holds the trial momentum at n + theta.
     * With @p decisions the bond, approach and slip decisions are recorded
     * or replayed. The ledger's impulse is that of each grain's corrections;
     * at a node with two drivers, the one of the higher grain number takes
     * the reaction. @p correction_time (s) is the time s the correction
     * stands for, which the volume weighting with a relaxation time uses.
     */
    ContactLedger
    apply(Grains           &grains,
          const double      correction_time,
          const Evaluation  evaluation = Evaluation::final,
          ContactDecisions *decisions  = nullptr);

    /** Pairs of grains bonded now (the same on every rank). */
    unsigned int
    n_bonded_pairs() const;

    /** Pairs whose bond has broken so far. */
    unsigned int
    n_debonded_pairs() const;

    /** The bonds and their history (checkpoints). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &bonds &bonds_formed &n_debonded;
    }

  private:
    struct Entry
    {
      unsigned int node;
      unsigned int grain;
      unsigned int dof;
    };

    /** One grain's share of a contact node and its corrections. */
    struct GrainAtNode
    {
      double         m;
      Tensor<1, dim> p;
      /** The mass gradient n_g, Eq. (48). */
      Tensor<1, dim> normal;
      /** sum_p m_p s_ip (x_p - x_i) of the grain. */
      Tensor<1, dim> offset;
      Tensor<1, dim> dp_normal;
      Tensor<1, dim> dp_friction;
      Tensor<1, dim> dp_bond;
    };

    /** The grains at one contact node, entries [begin, end). */
    struct NodeGroup
    {
      unsigned int             begin;
      unsigned int             end;
      std::vector<GrainAtNode> grains;
      /** Total mass and mass-gradient sum. */
      double         M;
      Tensor<1, dim> normal_sum;
      /** The fraction of the approach the normal correction removes: the
       *  volume fraction V_f (55), its relaxation, or 1. */
      double weight;
      /** The group's entry of a driven grain, or -1. */
      int driver;
      /** The centre-of-mass velocity (50), or the driver's. */
      Tensor<1, dim> v_cm;
    };

    /** List the nodes where two or more grains have mass in entries,
     *  sorted by node and grain. */
    void
    find_contact_nodes(const Grains &grains);

    /** Whether a grain of entries [begin, end) owns its DoFs here. */
    bool
    owned_here(const Grains      &grains,
               const unsigned int begin,
               const unsigned int end) const;

    /**
     * Gather the masses, momenta, normals and volumes of the grains at the
     * node of entries [begin, end) into group, its centre-of-mass
     * velocity (recorded as the @p group_index-th frozen velocity, or
     * replayed from it, as @p evaluation asks) and the weight of its
     * normal correction over @p correction_time.
     */
    void
    gather(const Grains      &grains,
           const unsigned int begin,
           const unsigned int end,
           const Evaluation   evaluation,
           const unsigned int group_index,
           const double       correction_time);

    /**
     * The bond, normal (49)-(51) and friction (52)-(54) corrections of each
     * grain of the group, before Eq. (11). Whether any grain is corrected.
     */
    bool
    correct(const Grains     &grains,
            const Evaluation  evaluation,
            ContactDecisions *decisions);

    /**
     * Remove the group's net correction in proportion to mass, Eq. (11)
     * (unless a driver takes it or the grains are decoupled), add the
     * corrections to the owned momenta and book their impulse and work.
     */
    void
    redistribute(Grains          &grains,
                 const Evaluation evaluation,
                 ContactLedger   &ledger);

    /**
     * The gap check: grain k's material at the node (its mean position)
     * and that of the other grains there are less than one cell apart
     * along @p n_g, the cell's extent in that direction.
     */
    bool
    within_a_cell(const unsigned int k, const Tensor<1, dim> &n_g) const;

    /**
     * Bond the pairs of bondable materials that share a node at the start.
     * Collective.
     */
    void
    form_bonds();

    /**
     * Whether the grain of entry begin + k is bonded to another grain at
     * this node and the bond holds: its normal traction is below
     * sigma_bond, Eq. (12), or @p check_strength is false. A bond that
     * fails is queued to break.
     */
    bool
    bonded_to_node(const Grains         &grains,
                   const unsigned int    begin,
                   const unsigned int    end,
                   const unsigned int    k,
                   const Tensor<1, dim> &normal,
                   const bool            check_strength);

    /** Break the queued bonds on every rank. Collective. */
    void
    break_bonds();

    /** One past the last entry at the node of entries[begin]. */
    unsigned int
    node_group_end(const unsigned int begin) const;

    double
    bond_strength(const unsigned int a, const unsigned int b) const;

    MPI_Comm
    communicator() const;

    const GridNodes<dim>            &grid_nodes;
    const parameters::Contact       &parameters;
    const std::vector<unsigned int> &grain_material;
    const PrescribedMotion<dim>     &prescribed_motion;
    /** tau_V (s) of the volume weighting. */
    const double relaxation_time;
    /** Whether some pair of materials bonds. */
    const bool bonding;
    /** Scratch: grains with mass per grid node (zero between calls). */
    std::vector<unsigned int> grains_at_node;
    std::vector<Entry>        entries;
    /** Scratch: the node group being corrected. */
    NodeGroup group;
    /** Bonded pairs (smaller grain index first). */
    std::set<std::pair<unsigned int, unsigned int>> bonds;
    bool                                            bonds_formed = false;
    unsigned int                                    n_debonded   = 0;
    /** Pairs whose bond failed in this step, flattened. */
    std::vector<unsigned int> broken;
    /** Centre-of-mass velocity of each corrected node group, recorded by
     *  Evaluation::trial_and_freeze. */
    std::vector<Tensor<1, dim>> frozen_velocity;
  };
} // namespace gmpm

#endif
