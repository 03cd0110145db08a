#ifndef gmpm_integrators_theta_residual_h
#define gmpm_integrators_theta_residual_h

#include <gmpm/contact/grain_contact.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/integrators/step_context.h>
#include <gmpm/integrators/time_integrator.h>
#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/solvers/nonlinear_system.h>

#include <deal.II/base/tensor.h>

#include <limits>

namespace gmpm
{
  /**
   * The nonlinear residual of one implicit theta step, Section 6.
   *
   * Unknowns: the grid velocity v^theta = theta v^1 + (1 - theta) v^0 of
   * every grain at its locally owned nodes with mass (not periodic images,
   * not driven grains, whose velocity is prescribed), concatenated grain
   * by grain and component by component, Eqs. (92)-(95).
   *
   * Residual at node i of grain g, Eq. (105) times theta dt:
   *   F_gi = m_gi v_gi^theta - [m_gi v_gi^0 + theta dt (f_gi + m_gi g)
   *          + contact and wall correction],
   * with f_gi the internal force from the trial stresses and volumes at
   * n + theta, Eqs. (38)-(41), and the correction of Eqs. (49)-(55) with
   * phi = theta. F is piecewise smooth: perturbed evaluations keep the
   * contact decisions of the last Newton iterate (ContactDecisions). F is a
   * momentum, so ||F|| / (V_char sum_p m_p) of Eqs. (96), (106) is
   * dimensionless. It is mass weighted: nodes of tiny mass at grain edges give
   * tiny rows, not stiff ones.
   *
   * Evaluating the residual changes only scratch fields of the grains
   * (new_velocity(), new_momentum(), force(), nodal stress), never the
   * material points: the shape functions cached by the transfer's locate()
   * are reused, and commit() alone updates the points' state.
   */
  template <int dim>
  class ThetaResidual : public solvers::NonlinearSystem
  {
  public:
    using Grains = std::vector<std::unique_ptr<GrainField<dim>>>;

    using Coupling = parameters::PreconditionerCoupling;

    /**
     * The walls and prescribed motion must be set to time n + theta.
     * @p coupling chooses the residual the preconditioner approximates:
     * per grain, the simplified residual (114); contact, the Newton
     * residual on its branch, with the grains coloured so that grains
     * sharing a node never share a colour (collective then).
     */
    ThetaResidual(const StepContext<dim> &context,
                  Grains                 &grains,
                  const double            dt,
                  const double            theta,
                  const Coupling          coupling = Coupling::per_grain);

    /** Simplified per grain, linearized with contact coupling,
     *  uncorrected with contact coupling by iterate. */
    Residual
    preconditioned_residual() const override;

    unsigned int
    n_local_unknowns() const override;

    void
    residual(const double *x, double *F, const Residual kind) override;

    unsigned int
    colour(const unsigned int i) const override;

    unsigned int
    n_colours() const override;

    /** The lumped mass m_gi: the Jacobian's diagonal as dt -> 0. */
    double
    fallback_diagonal(const unsigned int i) const override;

    /** dim: the unknowns are numbered node by node. */
    unsigned int
    unknowns_per_node() const override;

    /** The background grid. */
    Lattice
    lattice() const override;

    /** Block: the grain. */
    Location
    location(const unsigned int i) const override;

    /**
     * The internal force at node i depends on the velocities of the nodes
     * of the cells around i only (Eqs. (38)-(41)), so an entry couples two
     * DoFs of one footprint cell: of one grain when the simplified
     * residual corrects each grain on its own (Eq. (114)); with contact
     * coupling also of two grains that both have mass at the row's node,
     * through the centre-of-mass velocity there (50).
     */
    void
    jacobian_entries(const unsigned int        c,
                     const double             *difference,
                     std::vector<MatrixEntry> &entries) override;

    /**
     * C at @p x by one internal force (the transfer at @p x) and, per
     * grain class and velocity component, one application of the contact
     * and wall corrections to the trial momenta perturbed at the unknowns
     * of that class and component, on the branch of the last newton
     * evaluation. The classes are those of contact coupling.
     */
    void
    correction_jacobian(const std::vector<double> &x,
                        const double               b,
                        const double               v_char,
                        std::vector<MatrixEntry>  &entries) override;

    /**
     * CoarseParticleLevels from the committed points (their stress and
     * volume at n), each grain's elasticity and theta dt.
     */
    std::unique_ptr<solvers::CoarseLevels>
    coarse_levels(const unsigned int n_levels) override;

    /** The predictor v^theta = v^0 at the unknowns. */
    std::vector<double>
    initial_guess() const;

    /**
     * Whether the unknowns are those of @p layout (from unknown_layout()
     * of an earlier residual) on every rank. Collective.
     */
    bool
    has_layout(const std::vector<unsigned int> &layout) const;

    /** The (grain, DoF) pairs of the unknowns, flattened. */
    std::vector<unsigned int>
    unknown_layout() const;

    /**
     * The smallest V^1 / V^0 of any point, Eq. (39), at the last newton
     * evaluation, over all ranks. Collective.
     */
    double
    min_volume_ratio() const;

    /** sum_p m_p over all ranks (for F_scale, Eq. (106)). */
    double
    total_mass() const;

    /**
     * The solution @p x becomes the step: stresses, strains and volumes
     * of the points move to level 1, bonds that fail break, and each
     * grain's new_velocity() holds v^1 = (v^theta - (1 - theta) v^0) /
     * theta, with v^theta = @p x shifted per grain and component by the
     * mean of the residual, - sum_i F_i / sum_i m_i, so that momentum is
     * conserved to round-off at any Newton tolerance. Returns the contact and
     * wall ledgers (the work over the whole step: the corrections act on the
     * momentum at n + theta, so their work is divided by theta, Eq. (74)) and
     * this rank's strain part of the theta term of Eq. (85) in
     * theta_dissipation, before the factor theta - 1/2. If the last
     * evaluation of the internal force was at @p x on every rank (NOX
     * evaluates the residual at its solution last), its grid force is
     * reused and only the points are visited. Collective.
     */
    StepReport
    commit(const std::vector<double> &x);

  private:
    struct Unknown
    {
      unsigned int grain;
      unsigned int dof;
    };

    /** Put v^theta from @p x (and the prescribed velocities) into every
     *  grain's new_velocity(), ghosts and periodic images included. */
    void
    set_trial_velocity(const double *x);

    /**
     * set_trial_velocity(@p x), then the grid force of the trial stresses
     * (38)-(41) into every grain's force(), remembered with @p x for
     * commit(); returns this rank's smallest V^1 / V^0.
     */
    double
    trial_internal_force(const double *x);

    const StepContext<dim> &context;
    Grains                 &grains;
    const double            dt;
    const double            theta;
    const Coupling          coupling;
    std::vector<Unknown>    unknowns;
    /**
     * Per grain, its colour class for the probing: 0 for all per grain;
     * with contact coupling (and for C of contact by iterate), grains that have
     * mass at a common node get different classes (greedy, in the order of the
     * grains).
     */
    std::vector<unsigned int> grain_class;
    unsigned int              n_grain_classes = 1;
    /** A grain with mass at a grid node: the grain's local index of the
     *  node's first component (periodic images included). */
    struct NodeGrain
    {
      unsigned int node;
      unsigned int grain;
      unsigned int dof;
    };
    /**
     * With either contact coupling, every node where a grain with unknowns has
     * mass, owned or ghost, sorted by grid-local node and grain.
     */
    std::vector<NodeGrain> node_grains;

    /** The entries of node_grains at grid-local node @p node. */
    std::pair<typename std::vector<NodeGrain>::const_iterator,
              typename std::vector<NodeGrain>::const_iterator>
    grains_at_node(const unsigned int node) const;

    /** Fill grain_class for contact coupling. Collective. */
    void
    colour_grains();
    /**
     * For every grain and local DoF (owned, ghost and periodic image), the
     * global index of the unknown it stands for and that unknown's colour
     * (-1 where there is none), made by number_unknowns() on first use.
     */
    std::vector<std::vector<std::int64_t>> unknown_index;
    std::vector<std::vector<int>>          unknown_colour;
    /** Per grain, ParticleGridTransfer::point_stencils(). */
    std::vector<std::vector<const unsigned int *>> point_stencils;

    /** Fill unknown_index, unknown_colour and point_stencils. Collective. */
    void
    number_unknowns();

    /** Recorded at newton evaluations, replayed at perturbed ones. */
    ContactDecisions decisions;
    /** This rank's smallest V^1 / V^0 at the last newton evaluation. */
    double newton_volume_ratio = std::numeric_limits<double>::infinity();
    /**
     * The unknowns of the last trial_internal_force() and the transfer's
     * assembled_force_count() after it.
     */
    std::vector<double> force_velocity;
    unsigned long       force_count = std::numeric_limits<unsigned long>::max();
  };
} // namespace gmpm

#endif
