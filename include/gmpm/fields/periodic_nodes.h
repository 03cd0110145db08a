#ifndef gmpm_fields_periodic_nodes_h
#define gmpm_fields_periodic_nodes_h

#include <gmpm/grid/background_grid.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <utility>
#include <vector>

namespace gmpm
{
  /**
   * The grid nodes on the upper side of a periodic direction are images of
   * those on the lower side. After a particle-to-grid sum, fold() adds each
   * image into its lower node and zeroes it, so every quantity lives once,
   * on the lower node (the image then has no mass and takes part in no
   * contact or wall correction); unfold() copies a nodal velocity back to
   * the images, which the particles next to the upper side read.
   *
   * Works on the vertex DoFs of a vector-valued Q1 DoFHandler, or on a
   * subset of them (a grain's footprint); an image whose lower node is
   * outside the subset carries nothing and is skipped. Directions are folded
   * one after the other, so corner nodes of two periodic directions end on the
   * lowest corner.
   */
  template <int dim>
  class PeriodicNodes
  {
  public:
    using Vector = LinearAlgebra::distributed::Vector<double>;

    /** Find the (image, lower node) pairs whose image is locally owned. */
    void
    reinit(const BackgroundGrid<dim>         &grid,
           const DoFHandler<dim>             &dof_handler,
           const Utilities::MPI::Partitioner &partitioner);

    /**
     * The pairs of @p whole_grid (reinit() on the grid-wide DoFHandler)
     * whose image and lower node are both DoFs of a subset of the grid
     * nodes, in the local numbering of @p partitioner: @p to_grid maps
     * local DoFs to the grid's local DoFs, @p from_grid maps back
     * (numbers::invalid_unsigned_int for grid DoFs outside the subset).
     * Images must be locally owned in both numberings.
     */
    void
    reinit(const PeriodicNodes<dim>          &whole_grid,
           const std::vector<unsigned int>   &to_grid,
           const std::vector<unsigned int>   &from_grid,
           const Utilities::MPI::Partitioner &partitioner);

    /** @p v holds summed owned entries; on return also up-to-date ghosts.
     *  Collective. */
    void
    fold(Vector &v) const;

    /** @p v has up-to-date ghosts on the lower nodes; on return the images
     *  and the ghosts are set. Collective. */
    void
    unfold(Vector &v) const;

  private:
    /** Directions that are periodic (the same on every rank). */
    std::vector<unsigned int> directions;
    /** Per entry of directions: local (image, lower node) DoF pairs. */
    std::vector<std::vector<std::pair<unsigned int, unsigned int>>> pairs;
    mutable Vector                                                  scratch;
  };
} // namespace gmpm

#endif
