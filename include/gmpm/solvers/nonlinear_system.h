#ifndef gmpm_solvers_nonlinear_system_h
#define gmpm_solvers_nonlinear_system_h

#include <gmpm/solvers/coarse_levels.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mpi.h>
#include <vector>

namespace gmpm
{
  namespace solvers
  {
    /**
     * A distributed nonlinear system F(x) = 0 as the Newton-Krylov solver
     * sees it (Section 5): each rank owns n_local_unknowns() entries of x
     * and F. Every member is collective.
     */
    class NonlinearSystem
    {
    public:
      /**
       * One entry of the preconditioned residual's Jacobian, by global unknown
       * index: the local unknowns of rank r are numbered after those of
       * ranks 0, ..., r - 1.
       */
      struct MatrixEntry
      {
        std::int64_t row;
        std::int64_t column;
        double       value;
      };

      /** Which residual to evaluate. */
      enum class Residual
      {
        /**
         * The Newton residual F, Eq. (105). It also records what the other
         * kinds keep from this point: its branch of the piecewise smooth F
         * (contact decisions) and the contact centre-of-mass velocities.
         */
        newton,
        /**
         * F at a perturbation of the point of the last newton evaluation,
         * on that point's branch (for J r).
         */
        linearized,
        /**
         * The simplified residual F~ of Eq. (114), with the centre-of-mass
         * velocities of the point of the last newton evaluation, on its
         * branch (for the preconditioner).
         */
        simplified,
        /**
         * F without the contact and wall corrections: the grains' trial
         * momenta alone, grain by grain. With correction_jacobian() it
         * gives the Jacobian of the Newton residual on the branch of any
         * iterate (J = M - C (M - J_u), M the lumped mass).
         */
        uncorrected
      };

      /**
       * The residual the preconditioners approximate, probe and apply
       * (written F~ below): simplified, or linearized to keep the blocks
       * coupled where they share a node. colour() and jacobian_entries()
       * describe its Jacobian.
       */
      virtual Residual
      preconditioned_residual() const = 0;

      /**
       * The uniform grid lattice the unknowns live on (for the geometric
       * multigrid and the rigid-body modes of algebraic multigrid):
       * directions 0, ..., dim - 1; a periodic direction has n_cells nodes
       * with indices taken modulo n_cells.
       */
      struct Lattice
      {
        unsigned int                dim = 0;
        std::array<unsigned int, 3> n_cells{{0, 0, 0}};
        std::array<bool, 3>         periodic{{false, false, false}};
        std::array<double, 3>       spacing{{0, 0, 0}};
      };

      /**
       * Where a local unknown lives: its block (the grain: the unit of
       * coarsening of the geometric multigrid; with the simplified
       * residual, unknowns of different blocks never share a row of its
       * Jacobian), the lattice index of its node and its velocity
       * component.
       */
      struct Location
      {
        unsigned int                block;
        std::array<unsigned int, 3> node;
        unsigned int                component;
      };

      virtual ~NonlinearSystem() = default;

      virtual unsigned int
      n_local_unknowns() const = 0;

      /**
       * @p F = residual at @p x. Must not change the committed state:
       * evaluating twice at the same x gives the same F.
       */
      virtual void
      residual(const double *x, double *F, const Residual kind) = 0;

      /**
       * Probing colour of local unknown @p i: two unknowns of one colour
       * never enter the same row of the Jacobian of
       * preconditioned_residual().
       */
      virtual unsigned int
      colour(const unsigned int i) const = 0;

      /** Number of probing colours (the same on every rank). */
      virtual unsigned int
      n_colours() const = 0;

      /**
       * A positive stand-in for the diagonal of the Jacobian at @p i,
       * used where probing gives a non-positive entry (the lumped mass).
       */
      virtual double
      fallback_diagonal(const unsigned int i) const = 0;

      /**
       * Unknowns per node: consecutive local unknowns in blocks of this
       * size belong to one node (the components of its velocity).
       */
      virtual unsigned int
      unknowns_per_node() const = 0;

      virtual Lattice
      lattice() const = 0;

      virtual Location
      location(const unsigned int i) const = 0;

      /**
       * Append to @p entries the Jacobian entries of
       * preconditioned_residual() in the columns of colour @p c, read from @p difference:
       * (F~(x + eps e_c) - F~(x)) / eps on the local unknowns, with e_c the
       * sum of the unit vectors of colour c. Since no two unknowns of one
       * colour share a row, entry i of the difference is J~_ij of the one
       * column j of colour c that couples to row i. Rows may belong to
       * other ranks, and an entry may be appended by several ranks (with
       * the same value). Collective.
       */
      virtual void
      jacobian_entries(const unsigned int        c,
                       const double             *difference,
                       std::vector<MatrixEntry> &entries) = 0;

      /**
       * The entries of C, the Jacobian of the contact and wall corrections
       * with respect to the trial momenta, at @p x on the branch of the
       * last newton evaluation (which must have been at @p x): the
       * corrections act node by node, so C couples the unknowns of one
       * node only (of every grain there). Each row of a local unknown gets
       * every nonzero entry (the identity where nothing is corrected; no
       * entry where a wall fixes the momentum). @p b and @p v_char set the
       * finite-difference step as in finite_difference_step(). Only for a
       * system whose preconditioned_residual() is uncorrected. Collective.
       */
      virtual void
      correction_jacobian(const std::vector<double> &x,
                          const double               b,
                          const double               v_char,
                          std::vector<MatrixEntry>  &entries);

      /**
       * The coarse levels of the multilevel preconditioner (Section 7.2)
       * at the committed state, at most @p n_levels levels counting the
       * unknowns' own: self-contained, so they may outlive the system.
       * None (null) by default: the V-cycle is then weighted Jacobi.
       * Collective.
       */
      virtual std::unique_ptr<CoarseLevels>
      coarse_levels(const unsigned int n_levels);
    };


    /**
     * Location @p l on @p lattice as one integer, ordered like (block,
     * node, component): the identity of an unknown across systems.
     */
    std::int64_t
    location_key(const NonlinearSystem::Location &l,
                 const NonlinearSystem::Lattice  &lattice);


    /**
     * Finite-difference step for J r ~ (F(x + eps r) - F(x)) / eps,
     * Eqs. (101)-(102): eps = b (sum_i |x_i| / N + v_char) / ||r||_2, so
     * that eps r has the size b times the mean velocity; v_char keeps the
     * step finite for a body at rest. Zero if r = 0. Collective.
     */
    double
    finite_difference_step(const std::vector<double> &x,
                           const std::vector<double> &r,
                           const double               b,
                           const double               v_char,
                           const MPI_Comm             communicator);

    /**
     * Probing of the Jacobian of the preconditioned residual F~ at @p x,
     * Eq. (115): for each colour c, one evaluation of F~ at x + eps e_c,
     * with e_c the sum of the unit vectors of colour c and eps from
     * finite_difference_step(), and @p use(c, D) with D = (F~(x + eps e_c)
     * - @p F0) / eps on the local unknowns. @p F0 is F~ at @p x, after a
     * newton evaluation at @p x. Collective.
     */
    void
    for_each_probe(NonlinearSystem           &system,
                   const std::vector<double> &x,
                   const std::vector<double> &F0,
                   const double               b,
                   const double               v_char,
                   const MPI_Comm             communicator,
                   const std::function<void(unsigned int,
                                            const std::vector<double> &)> &use);


    /**
     * Diagonal of the Jacobian of the preconditioned residual F~ at @p x
     * by probing, Eq. (115): one residual evaluation per colour with the
     * unit vectors of that colour summed. @p F0 is F~ at
     * @p x, after a newton evaluation at @p x. Entries that come out
     * non-positive or non-finite take fallback_diagonal(). If
     * @p diagonal_only is given, it marks the rows whose entries in the
     * other colours' columns are all below 1e-12 times the diagonal (nodes
     * a wall holds, whose velocity F~ sets without the others).
     * Collective.
     */
    std::vector<double>
    probe_diagonal(NonlinearSystem           &system,
                   const std::vector<double> &x,
                   const std::vector<double> &F0,
                   const double               b,
                   const double               v_char,
                   const MPI_Comm             communicator,
                   std::vector<bool>         *diagonal_only = nullptr);
  } // namespace solvers
} // namespace gmpm

#endif
