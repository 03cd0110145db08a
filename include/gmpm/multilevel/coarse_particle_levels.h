#ifndef gmpm_multilevel_coarse_particle_levels_h
#define gmpm_multilevel_coarse_particle_levels_h

#include <gmpm/solvers/coarse_levels.h>
#include <gmpm/solvers/nonlinear_system.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mpi.h>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The coarse levels of the paper's multilevel preconditioner, Section
   * 7.2: coarse particles built recursively by the five rules of Section 7
   * (one per occupied cell of the level below and grain, at the centre of
   * mass of that cell's particles, with their summed mass and volume and
   * their volume-weighted stress), Q1 shape functions on grids of 2^l times
   * the spacing, and on each level l the simplified residual's operator
   * M^l y of Eq. (118),
   *
   *   (M^l y)_I = m_I y_I
   *             + (theta dt)^2 sum_p V_p (T : grad^s y + sigma_p tr grad y)
   *                                      . grad N_I(x_p),
   *
   * the derivative of F~^l of Eq. (114) (scaled by theta dt as the residual
   * of ThetaResidual) with the elastic tangent T of each grain's material:
   * the finite difference (118) is this to O(eps), and does not depend on
   * the base velocity v_l^n of the perturbation. Coarse levels carry
   * neither walls nor contact (the fine unknowns that walls hold are left
   * out of the prolongation by the V-cycle). Restriction is mass weighted,
   * s_I = m_I sum_i w_Ii E_i / sum_i w_Ii m_i, with w the bilinear weights
   * of the prolongation; prolongation is bilinear (trilinear in 3D).
   *
   * The levels are distributed: each coarse particle lives on one rank
   * (the one that holds most of the mass it is made of), each coarse node
   * is owned by one rank (the one whose particles give it most of its
   * lumped mass) and seen as a ghost by the ranks whose particles or
   * unknowns below refer to it. A level's vectors hold this rank's owned
   * unknowns, numbered in the order of (grain, node) within each rank; the
   * sums of vmult(), restriction and hold() are exchanged with the owners
   * (Utilities::MPI::Partitioner). Owners are agreed on by gathering the
   * keys of each level's particles and nodes on every rank, as the
   * geometric multigrid's prolongation does; all other coarse work is
   * divided among the ranks. 1 and N ranks build the same levels up to the
   * order of the sums over the ranks (round-off).
   */
  template <int dim>
  class CoarseParticleLevels : public solvers::CoarseLevels
  {
  public:
    static constexpr unsigned int n_nodes =
      GeometryInfo<dim>::vertices_per_cell;

    /**
     * A material point of the run's grid: its grain, its cell (the lattice
     * index of the cell's lowest node) and its position in that cell in
     * [0, 1]^dim, its mass, volume and stress.
     */
    struct FinePoint
    {
      unsigned int                  grain;
      std::array<unsigned int, dim> cell;
      Point<dim>                    xi;
      double                        mass;
      double                        volume;
      SymmetricTensor<2, dim>       stress;
    };

    /** Lame parameters of a grain's elasticity T (Pa). */
    struct Elasticity
    {
      double lambda;
      double mu;
    };

    /** Totals of one level's particles over all ranks (for checks). */
    struct Summary
    {
      unsigned int   n_particles = 0;
      unsigned int   n_unknowns  = 0;
      double         mass        = 0;
      double         volume      = 0;
      Tensor<1, dim> first_moment;
      /** sum_I m_I over the level's nodes. */
      double nodal_mass = 0;
      /** Cells of the level's grid along each direction. */
      std::array<unsigned int, dim> n_cells;
      /** The most particles and owned unknowns of one rank. */
      unsigned int max_particles_per_rank = 0;
      unsigned int max_unknowns_per_rank  = 0;
    };

    /**
     * Build at most @p n_levels - 1 coarse levels from this rank's
     * @p points. @p lattice is that of the system's unknowns, whose
     * locations and lumped masses on this rank are @p fine_unknowns and
     * @p fine_mass; @p theta_dt is theta dt (s). Coarsening stops early
     * where a level would have fewer than one cell along a direction or
     * a periodic direction has an odd number of cells. Collective.
     */
    CoarseParticleLevels(
      const std::vector<FinePoint>                          &points,
      const std::vector<Elasticity>                         &grain_elasticity,
      const solvers::NonlinearSystem::Lattice               &lattice,
      const std::vector<solvers::NonlinearSystem::Location> &fine_unknowns,
      const std::vector<double>                             &fine_mass,
      const double                                           theta_dt,
      const unsigned int                                     n_levels,
      const MPI_Comm                                         communicator);

    void
    hold(const std::vector<bool> &fixed) override;

    unsigned int
    n_levels() const override;

    /** This rank's unknowns of coarse level @p level. */
    unsigned int
    n_unknowns(const unsigned int level) const override;

    void
    vmult(const unsigned int         level,
          const std::vector<double> &y,
          std::vector<double>       &My) const override;

    const std::vector<double> &
    diagonal(const unsigned int level) const override;

    /** By 30 power iterations on D^-1 M^l from a start vector that depends
     *  on the unknowns' (grain, node, component) order only. */
    double
    max_eigenvalue(const unsigned int level) const override;

    void
    restrict_defect(const unsigned int         level,
                    const std::vector<double> &fine,
                    std::vector<double>       &coarse) const override;

    void
    prolongate(const unsigned int         level,
               const std::vector<double> &coarse,
               std::vector<double>       &fine) const override;

    /** The totals of coarse level @p level >= 1. Collective. */
    Summary
    summary(const unsigned int level) const;

    /**
     * Position of this rank's unknown @p i of coarse level @p level in
     * cells of the run's grid (node J of direction d at J 2^level), and
     * its component.
     */
    std::pair<Point<dim>, unsigned int>
    location(const unsigned int level, const unsigned int i) const;

    /** Whether hold() holds this rank's unknown @p i of coarse level
     *  @p level. */
    bool
    is_held(const unsigned int level, const unsigned int i) const;

  private:
    /** A grain and a cell or node of a level's grid as one number,
     *  ordered as (grain, index along direction 0, 1, ...). */
    using Key = std::int64_t;

    /** A particle of a coarse level, positioned in cells of the run's
     *  grid. */
    struct Particle
    {
      unsigned int            grain;
      Point<dim>              position;
      double                  mass;
      double                  volume;
      SymmetricTensor<2, dim> stress;
    };

    /** The sums of Section 7's rules over the particles of one cell and
     *  grain below (on one rank, or over all). */
    struct Sums
    {
      double                  mass   = 0;
      double                  volume = 0;
      Tensor<1, dim>          first_moment;
      SymmetricTensor<2, dim> volume_stress;

      void
      add(const Point<dim>              &x,
          const double                   m,
          const double                   V,
          const SymmetricTensor<2, dim> &sigma)
      {
        mass += m;
        volume += V;
        first_moment += m * x;
        volume_stress += V * sigma;
      }
    };

    /** The bilinear weights from a level to the unknowns of the level
     *  below on this rank, in compressed rows (one row per unknown below);
     *  the columns are the level's local unknowns (owned and ghost). */
    struct Weights
    {
      std::vector<unsigned int> row_start;
      std::vector<unsigned int> column;
      std::vector<double>       weight;
      /** Per row: whether its node lies on a coarse grid line (plane)
       *  normal to its velocity component. */
      std::vector<bool> on_normal_line;
    };

    struct Level
    {
      std::array<unsigned int, dim> n_cells;
      /** Cells of the run's grid per cell of this level, 2^l. */
      double scale;
      /** Cell edge lengths (m). */
      Tensor<1, dim> spacing;
      /** This rank's particles. */
      std::vector<Particle> particles;
      /** The keys of this rank's nodes, owned ones first; local unknown i
       *  is component i % dim at node i / dim. */
      std::vector<Key> nodes;
      /** The owned unknowns and the ghosts this rank's particles and rows
       *  below refer to. */
      std::shared_ptr<const Utilities::MPI::Partitioner> partitioner;
      /** Per owned unknown: the lumped mass m_I, the diagonal of M^l, the
       *  factor of the mass-weighted restriction, and the start vector of
       *  the power iteration. */
      std::vector<double> mass, diagonal, restriction_scale, start;
      /** The estimate of lambda_max(D^-1 M^l). */
      double max_eigenvalue = 1;
      /** Per particle: the first local unknown of each cell node (-1:
       *  none) and the shape gradients (1/m). */
      std::vector<std::array<int, n_nodes>>            particle_unknowns;
      std::vector<std::array<Tensor<1, dim>, n_nodes>> particle_gradients;
      /** Prolongation from this level to the one below. */
      Weights to_finer;
      /** Per local unknown: whether hold() holds it. */
      std::vector<bool> held;
      /** Scratch vectors over the local unknowns. */
      mutable LinearAlgebra::distributed::Vector<double> in, out;
    };

    /** The unknowns of the level below, as rows of the prolongation. */
    struct Rows
    {
      std::vector<Key>          nodes;
      std::vector<unsigned int> components;
      std::vector<double>       mass;
    };

    Key
    key(const unsigned int                   grain,
        const std::array<unsigned int, dim> &index) const;

    std::pair<unsigned int, std::array<unsigned int, dim>>
    unpack(Key k) const;

    /** The particles of a level from each rank's @p sums per cell and
     *  grain of the level below, on the rank that holds most of each
     *  one's mass. Collective. */
    std::vector<Particle>
    particles_from(const std::map<Key, Sums> &sums) const;

    /** Number the nodes of @p level with mass on any rank, fill its
     *  masses, shape caches and diagonal from its particles, and its
     *  prolongation to @p below. Collective. */
    void
    discretize(Level &level, const Rows &below) const;

    /** The power iteration for lambda_max(D^-1 M^l). Collective. */
    double
    estimate_max_eigenvalue(const unsigned int l) const;

    std::array<bool, dim> periodic;
    /** Nodes of the run's grid along a direction, plus one: the base of
     *  Key. */
    Key key_base;
    /** Per grain, its elasticity T. */
    std::vector<Elasticity> elasticity;
    double                  theta_dt;
    MPI_Comm                communicator;
    /** levels[l - 1] is coarse level l. */
    std::vector<Level> levels;
  };
} // namespace gmpm

#endif
