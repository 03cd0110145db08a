#include <gmpm/fields/footprints.h>

#include <deal.II/grid/grid_tools.h>

namespace gmpm
{
  template <int dim>
  void
  rebuild_footprints(
    const BackgroundGrid<dim>                     &grid,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const std::vector<bool>                       &rebuild,
    const std::vector<std::vector<unsigned int>>  &occupied_cells)
  {
    const auto        &tria    = grid.triangulation();
    const unsigned int n_cells = tria.n_active_cells();

    std::vector<unsigned int> rebuilt;
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (rebuild[g])
        rebuilt.push_back(g);
    if (rebuilt.empty())
      return;

    std::vector<std::vector<bool>> occupied(rebuilt.size());
    for (unsigned int r = 0; r < rebuilt.size(); ++r)
      {
        occupied[r].assign(n_cells, false);
        for (const unsigned int c : occupied_cells[rebuilt[r]])
          occupied[r][c] = true;
      }

    using Cell = typename Triangulation<dim>::active_cell_iterator;
    GridTools::exchange_cell_data_to_ghosts<
      std::vector<unsigned int>,
      parallel::distributed::Triangulation<dim>>(
      tria,
      [&](const Cell &cell) -> std_cxx17::optional<std::vector<unsigned int>> {
        std::vector<unsigned int> present;
        for (unsigned int r = 0; r < rebuilt.size(); ++r)
          if (occupied[r][cell->active_cell_index()])
            present.push_back(r);
        return present;
      },
      [&](const Cell &cell, const std::vector<unsigned int> &present) {
        for (const unsigned int r : present)
          occupied[r][cell->active_cell_index()] = true;
      });

    for (unsigned int r = 0; r < rebuilt.size(); ++r)
      grains[rebuilt[r]]->rebuild(occupied[r]);
  }


  template void
  rebuild_footprints<2>(const BackgroundGrid<2> &,
                        std::vector<std::unique_ptr<GrainField<2>>> &,
                        const std::vector<bool> &,
                        const std::vector<std::vector<unsigned int>> &);
  template void
  rebuild_footprints<3>(const BackgroundGrid<3> &,
                        std::vector<std::unique_ptr<GrainField<3>>> &,
                        const std::vector<bool> &,
                        const std::vector<std::vector<unsigned int>> &);
} // namespace gmpm
