#include <gmpm/fields/footprints.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <numeric>

namespace gmpm
{
  namespace
  {
    /**
     * Add to each sorted list of locally owned cells @p lists[r] the ghost
     * cells that their owners have in their list r, and sort it again.
     * Collective.
     */
    template <int dim>
    void
    add_ghost_cells(const parallel::distributed::Triangulation<dim> &tria,
                    std::vector<std::vector<unsigned int>>          &lists)
    {
      std::vector<std::pair<unsigned int, unsigned int>> cell_and_list;
      for (unsigned int r = 0; r < lists.size(); ++r)
        for (const unsigned int c : lists[r])
          cell_and_list.emplace_back(c, r);
      std::sort(cell_and_list.begin(), cell_and_list.end());

      using Cell = typename Triangulation<dim>::active_cell_iterator;
      GridTools::exchange_cell_data_to_ghosts<
        std::vector<unsigned int>,
        parallel::distributed::Triangulation<dim>>(
        tria,
        [&](
          const Cell &cell) -> std_cxx17::optional<std::vector<unsigned int>> {
          std::vector<unsigned int> present;
          for (auto e =
                 std::lower_bound(cell_and_list.begin(),
                                  cell_and_list.end(),
                                  std::make_pair(cell->active_cell_index(),
                                                 0u));
               e != cell_and_list.end() &&
               e->first == cell->active_cell_index();
               ++e)
            present.push_back(e->second);
          return present;
        },
        [&](const Cell &cell, const std::vector<unsigned int> &present) {
          for (const unsigned int r : present)
            lists[r].push_back(cell->active_cell_index());
        });
      for (auto &list : lists)
        std::sort(list.begin(), list.end());
    }


    /** Rebuild grain rebuilt[r] on the sorted owned cells @p footprint[r]. */
    template <int dim>
    void
    build_footprints(const BackgroundGrid<dim>                     &grid,
                     const GridNodes<dim>                          &grid_nodes,
                     std::vector<std::unique_ptr<GrainField<dim>>> &grains,
                     const std::vector<unsigned int>               &rebuilt,
                     std::vector<std::vector<unsigned int>>        &footprint)
    {
      if (Utilities::MPI::n_mpi_processes(
            grid.triangulation().get_communicator()) > 1)
        add_ghost_cells(grid.triangulation(), footprint);
      std::vector<unsigned int> grid_to_grain(grid_nodes.n_local_nodes() * dim,
                                              numbers::invalid_unsigned_int);
      for (unsigned int r = 0; r < rebuilt.size(); ++r)
        grains[rebuilt[r]]->rebuild(footprint[r], grid_to_grain);
    }
  } // namespace


  template <int dim>
  void
  rebuild_footprints(
    const BackgroundGrid<dim>                     &grid,
    const GridNodes<dim>                          &grid_nodes,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const std::vector<bool>                       &rebuild,
    const std::vector<std::vector<unsigned int>>  &occupied_cells)
  {
    std::vector<unsigned int> rebuilt;
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (rebuild[g])
        rebuilt.push_back(g);
    if (rebuilt.empty())
      return;
    const bool parallel = Utilities::MPI::n_mpi_processes(
                            grid.triangulation().get_communicator()) > 1;

    std::vector<std::vector<unsigned int>> occupied(rebuilt.size());
    for (unsigned int r = 0; r < rebuilt.size(); ++r)
      {
        occupied[r] = occupied_cells[rebuilt[r]];
        std::sort(occupied[r].begin(), occupied[r].end());
        occupied[r].erase(std::unique(occupied[r].begin(), occupied[r].end()),
                          occupied[r].end());
      }
    if (parallel)
      add_ghost_cells(grid.triangulation(), occupied);

    // The footprint: cells sharing a vertex with an occupied cell.
    std::vector<std::vector<unsigned int>> footprint(rebuilt.size());
    for (unsigned int r = 0; r < rebuilt.size(); ++r)
      {
        for (const unsigned int c : occupied[r])
          for (const unsigned int near : grid.vertex_neighbourhood(c))
            if (grid.is_locally_owned(near))
              footprint[r].push_back(near);
        std::sort(footprint[r].begin(), footprint[r].end());
        footprint[r].erase(std::unique(footprint[r].begin(),
                                       footprint[r].end()),
                           footprint[r].end());
      }
    build_footprints(grid, grid_nodes, grains, rebuilt, footprint);
  }


  template <int dim>
  void
  restore_footprints(const BackgroundGrid<dim>                     &grid,
                     const GridNodes<dim>                          &grid_nodes,
                     std::vector<std::unique_ptr<GrainField<dim>>> &grains,
                     std::vector<std::vector<unsigned int>>         owned_cells)
  {
    AssertDimension(owned_cells.size(), grains.size());
    for (auto &cells : owned_cells)
      std::sort(cells.begin(), cells.end());
    std::vector<unsigned int> all(grains.size());
    std::iota(all.begin(), all.end(), 0u);
    build_footprints(grid, grid_nodes, grains, all, owned_cells);
  }


  template void
  rebuild_footprints<2>(const BackgroundGrid<2> &,
                        const GridNodes<2> &,
                        std::vector<std::unique_ptr<GrainField<2>>> &,
                        const std::vector<bool> &,
                        const std::vector<std::vector<unsigned int>> &);
  template void
  restore_footprints<2>(const BackgroundGrid<2> &,
                        const GridNodes<2> &,
                        std::vector<std::unique_ptr<GrainField<2>>> &,
                        std::vector<std::vector<unsigned int>>);
  template void
  restore_footprints<3>(const BackgroundGrid<3> &,
                        const GridNodes<3> &,
                        std::vector<std::unique_ptr<GrainField<3>>> &,
                        std::vector<std::vector<unsigned int>>);
  template void
  rebuild_footprints<3>(const BackgroundGrid<3> &,
                        const GridNodes<3> &,
                        std::vector<std::unique_ptr<GrainField<3>>> &,
                        const std::vector<bool> &,
                        const std::vector<std::vector<unsigned int>> &);
} // namespace gmpm
