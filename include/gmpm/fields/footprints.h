#ifndef gmpm_fields_footprints_h
#define gmpm_fields_footprints_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/grid/background_grid.h>

#include <memory>
#include <vector>

namespace gmpm
{
  /**
   * Rebuild the footprints of the grains g with @p rebuild[g] (the same on
   * every rank): @p occupied_cells[g] lists the locally owned active cells
   * holding a point of grain g (repeats allowed). Occupancy is sent to the
   * ghost cells of neighbouring ranks so that the one-cell halo crosses
   * rank boundaries, and the footprint is sent to the ghost cells so that
   * every rank knows the footprint around its nodes. Work is proportional
   * to the footprints (plus one pass over the ghost layer in parallel).
   * Collective.
   */
  template <int dim>
  void
  rebuild_footprints(
    const BackgroundGrid<dim>                     &grid,
    const GridNodes<dim>                          &grid_nodes,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const std::vector<bool>                       &rebuild,
    const std::vector<std::vector<unsigned int>>  &occupied_cells);

  /**
   * Set the footprint of every grain g to the locally owned active cells
   * @p owned_cells[g] (any order; resuming from a checkpoint, which keeps
   * the footprints as they were, halo and all). Collective.
   */
  template <int dim>
  void
  restore_footprints(const BackgroundGrid<dim>                     &grid,
                     const GridNodes<dim>                          &grid_nodes,
                     std::vector<std::unique_ptr<GrainField<dim>>> &grains,
                     std::vector<std::vector<unsigned int>> owned_cells);
} // namespace gmpm

#endif
