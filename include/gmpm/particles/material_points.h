#ifndef gmpm_particles_material_points_h
#define gmpm_particles_material_points_h

#include <gmpm/grid/background_grid.h>
#include <gmpm/parameters/grains.h>
#include <gmpm/parameters/materials.h>
#include <gmpm/particles/point_properties.h>

#include <deal.II/particles/particle_handler.h>

#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The material points of all grains (Section 3.1), kept in a deal.II
   * Particles::ParticleHandler with the property layout of
   * PointProperties. A particle is owned by the rank that owns its cell.
   */
  template <int dim>
  class MaterialPoints
  {
  public:
    /** Points with @p n_state material state variables each. */
    MaterialPoints(const BackgroundGrid<dim> &grid, const unsigned int n_state);

    /**
     * Seed every grain with the points of a regular k x k (x k) sub-grid of
     * each cell that fall inside its shape; m_p = rho V_p with V_p the cell
     * volume / k^dim, velocity the grain's, zero stress and strain.
     */
    void
    seed(const parameters::Grains<dim>   &grains,
         const parameters::Materials     &materials,
         const std::vector<unsigned int> &grain_material);

    /**
     * After the locations changed: find the new cells and reference
     * locations, hand particles to the ranks owning their cells, and drop
     * those that left the domain through an open side.
     */
    void
    sort_into_cells();

    Particles::ParticleHandler<dim> &
    handler();
    const Particles::ParticleHandler<dim> &
    handler() const;

    /** The communicator of the grid. */
    MPI_Comm
    communicator() const;

    /** Number of particles over all ranks. */
    types::particle_index
    n_global_points() const;

    /** Particles that left the domain so far (over all ranks). */
    types::particle_index
    n_lost_points() const;

    /**
     * Columns of a checkpoint row: particle id, the CellId of its cell
     * (4 numbers), location (dim), reference location (dim), properties.
     */
    unsigned int
    n_checkpoint_columns() const;

    /** This rank's points as checkpoint rows, in the handler's order. */
    std::vector<double>
    checkpoint_rows() const;

    /**
     * Replace the points by those of @p rows (every rank's rows, as
     * checkpoint_rows() wrote them) whose cell this rank owns, in the
     * order of @p rows, so that a run on as many ranks iterates them as the
     * checkpointed one did; @p n_lost is the count of n_lost_points().
     * Collective; throws if a point's cell is not in the grid.
     */
    void
    restore(const std::vector<double>  &rows,
            const types::particle_index n_lost);

  private:
    const BackgroundGrid<dim>      &grid;
    Particles::ParticleHandler<dim> particle_handler;
    types::particle_index           n_lost_local;
  };
} // namespace gmpm

#endif
