#include <gmpm/fields/periodic_nodes.h>

#include <deal.II/fe/fe.h>

#include <algorithm>

namespace gmpm
{
  template <int dim>
  void
  PeriodicNodes<dim>::reinit(const BackgroundGrid<dim>         &grid,
                             const DoFHandler<dim>             &dof_handler,
                             const Utilities::MPI::Partitioner &partitioner)
  {
    directions.clear();
    pairs.clear();
    for (unsigned int d = 0; d < dim; ++d)
      if (grid.is_periodic(d))
        directions.push_back(d);
    pairs.resize(directions.size());
    if (directions.empty())
      return;
    scratch.reinit(partitioner.locally_owned_range(),
                   partitioner.ghost_indices(),
                   partitioner.get_mpi_communicator());

    const double tolerance = 1e-6 * grid.cell_size().norm();
    std::vector<types::global_dof_index> image_dofs, lower_dofs;
    for (unsigned int r = 0; r < directions.size(); ++r)
      {
        const unsigned int d = directions[r];
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            if (!cell->is_locally_owned() || cell->active_fe_index() != 0)
              continue;
            const unsigned int f = 2 * d + 1;
            if (!cell->at_boundary(f) || !cell->has_periodic_neighbor(f))
              continue;
            const auto partner = cell->periodic_neighbor(f);
            if (partner->is_artificial() || partner->active_fe_index() != 0)
              continue;
            const auto &fe = cell->get_fe();
            image_dofs.resize(fe.n_dofs_per_cell());
            lower_dofs.resize(fe.n_dofs_per_cell());
            cell->get_dof_indices(image_dofs);
            partner->get_dof_indices(lower_dofs);
            for (unsigned int fv = 0; fv < GeometryInfo<dim>::vertices_per_face;
                 ++fv)
              {
                const unsigned int v =
                  GeometryInfo<dim>::face_to_cell_vertices(f, fv);
                Point<dim> x   = cell->vertex(v);
                x[d]           = partner->vertex(0)[d];
                unsigned int w = 0;
                while (w < GeometryInfo<dim>::vertices_per_cell &&
                       partner->vertex(w).distance(x) > tolerance)
                  ++w;
                Assert(w < GeometryInfo<dim>::vertices_per_cell,
                       ExcInternalError());
                for (unsigned int c = 0; c < dim; ++c)
                  {
                    const types::global_dof_index image =
                      image_dofs[fe.component_to_system_index(c, v)];
                    if (partitioner.in_local_range(image))
                      pairs[r].emplace_back(
                        partitioner.global_to_local(image),
                        partitioner.global_to_local(
                          lower_dofs[fe.component_to_system_index(c, w)]));
                  }
              }
          }
        std::sort(pairs[r].begin(), pairs[r].end());
        pairs[r].erase(std::unique(pairs[r].begin(), pairs[r].end()),
                       pairs[r].end());
      }
  }


  template <int dim>
  void
  PeriodicNodes<dim>::reinit(const PeriodicNodes<dim>          &whole_grid,
                             const std::vector<unsigned int>   &to_grid,
                             const std::vector<unsigned int>   &from_grid,
                             const Utilities::MPI::Partitioner &partitioner)
  {
    directions = whole_grid.directions;
    pairs.assign(directions.size(), {});
    if (directions.empty())
      return;
    scratch.reinit(partitioner.locally_owned_range(),
                   partitioner.ghost_indices(),
                   partitioner.get_mpi_communicator());
    for (unsigned int r = 0; r < directions.size(); ++r)
      {
        const auto &grid_pairs = whole_grid.pairs[r];
        for (unsigned int i = 0; i < partitioner.locally_owned_size(); ++i)
          {
            const auto grid_pair =
              std::lower_bound(grid_pairs.begin(),
                               grid_pairs.end(),
                               std::make_pair(to_grid[i], 0u));
            if (grid_pair == grid_pairs.end() || grid_pair->first != to_grid[i])
              continue;
            const unsigned int lower = from_grid[grid_pair->second];
            if (lower != numbers::invalid_unsigned_int)
              pairs[r].emplace_back(i, lower);
          }
      }
  }


  template <int dim>
  void
  PeriodicNodes<dim>::fold(Vector &v) const
  {
    for (const auto &direction_pairs : pairs)
      {
        scratch = 0;
        for (const auto &[image, lower] : direction_pairs)
          {
            scratch.local_element(lower) += v.local_element(image);
            v.local_element(image) = 0;
          }
        scratch.compress(VectorOperation::add);
        v += scratch;
      }
    v.update_ghost_values();
  }


  template <int dim>
  void
  PeriodicNodes<dim>::unfold(Vector &v) const
  {
    for (auto r = pairs.rbegin(); r != pairs.rend(); ++r)
      {
        for (const auto &[image, lower] : *r)
          v.local_element(image) = v.local_element(lower);
        v.update_ghost_values();
      }
  }


  template class PeriodicNodes<2>;
  template class PeriodicNodes<3>;
} // namespace gmpm
