#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>

namespace gmpm
{
  void
  velocity_from_momentum(const LinearAlgebra::distributed::Vector<double> &m,
                         const LinearAlgebra::distributed::Vector<double> &p,
                         LinearAlgebra::distributed::Vector<double>       &v)
  {
    const unsigned int n =
      m.locally_owned_size() + m.get_partitioner()->n_ghost_indices();
    for (unsigned int i = 0; i < n; ++i)
      v.local_element(i) =
        m.local_element(i) > 0 ? p.local_element(i) / m.local_element(i) : 0;
  }


  template <int dim>
  GridNodes<dim>::GridNodes(const BackgroundGrid<dim> &grid)
    : cell_edges(grid.cell_size())
    , finite_element(FE_Q<dim>(1), dim)
    , dofs(grid.triangulation())
  {
    dofs.distribute_dofs(finite_element);
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    total_mass.reinit(dofs.locally_owned_dofs(),
                      relevant,
                      grid.triangulation().get_communicator());
    total_momentum.reinit(total_mass);

    volume.reinit(total_mass);
    double cell_volume = 1;
    for (unsigned int d = 0; d < dim; ++d)
      cell_volume *= grid.cell_size()[d];
    std::vector<types::global_dof_index> dof_indices(
      finite_element.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dof_indices);
          for (const auto i : dof_indices)
            volume(i) += cell_volume / GeometryInfo<dim>::vertices_per_cell;
        }
    volume.compress(VectorOperation::add);
    periodic_nodes.reinit(grid, dofs, *volume.get_partitioner());
    periodic_nodes.fold(volume);

    const Utilities::MPI::Partitioner &nodes = partitioner();
    const unsigned int                 n_local =
      (nodes.locally_owned_size() + nodes.n_ghost_indices()) / dim;
    constexpr unsigned int n_vertices = GeometryInfo<dim>::vertices_per_cell;
    cell_node_table.assign(grid.triangulation().n_active_cells() * n_vertices,
                           numbers::invalid_unsigned_int);
    colour.assign(n_local, 0);
    index.resize(n_local);
    sides.assign(n_local, 0);
    owner.assign(n_local, nodes.this_mpi_process());
    unsigned int ghost = nodes.locally_owned_size() / dim;
    for (const auto &[rank, n_ghost_dofs] : nodes.ghost_targets())
      for (unsigned int j = 0; j < n_ghost_dofs / dim; ++j)
        owner[ghost++] = rank;

    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(dof_indices);
          unsigned int *cell_node =
            cell_node_table.data() + cell->active_cell_index() * n_vertices;
          for (unsigned int k = 0; k < n_vertices; ++k)
            {
              const unsigned int local = nodes.global_to_local(
                dof_indices[finite_element.component_to_system_index(0, k)]);
              // The dim DoFs of a vertex are consecutive, owned ones and
              // ghosts alike (ghosts are sorted by global index).
              Assert(local % dim == 0, ExcInternalError());
              cell_node[k]         = local / dim;
              colour[cell_node[k]] = grid.node_colour(cell->vertex(k));
              index[cell_node[k]]  = grid.node_index(cell->vertex(k));
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f))
              for (unsigned int v = 0; v < GeometryInfo<dim>::vertices_per_face;
                   ++v)
                sides[cell_node[GeometryInfo<dim>::face_to_cell_vertices(f,
                                                                         v)]] |=
                  1u << cell->face(f)->boundary_id();
        }
  }


  template <int dim>
  const unsigned int *
  GridNodes<dim>::cell_nodes(const unsigned int active_cell_index) const
  {
    return cell_node_table.data() +
           active_cell_index * GeometryInfo<dim>::vertices_per_cell;
  }


  template <int dim>
  unsigned int
  GridNodes<dim>::n_local_nodes() const
  {
    return colour.size();
  }


  template <int dim>
  const std::array<unsigned int, dim> &
  GridNodes<dim>::node_index(const unsigned int node) const
  {
    return index[node];
  }


  template <int dim>
  unsigned int
  GridNodes<dim>::node_colour(const unsigned int node) const
  {
    return colour[node];
  }


  template <int dim>
  unsigned int
  GridNodes<dim>::node_sides(const unsigned int node) const
  {
    return sides[node];
  }


  template <int dim>
  unsigned int
  GridNodes<dim>::node_owner(const unsigned int node) const
  {
    return owner[node];
  }


  template <int dim>
  types::global_dof_index
  GridNodes<dim>::node_global_index(const unsigned int node) const
  {
    return partitioner().local_to_global(node * dim) / dim;
  }


  template <int dim>
  const PeriodicNodes<dim> &
  GridNodes<dim>::periodic() const
  {
    return periodic_nodes;
  }


  template <int dim>
  const typename GridNodes<dim>::Vector &
  GridNodes<dim>::node_volume() const
  {
    return volume;
  }


  template <int dim>
  const Tensor<1, dim> &
  GridNodes<dim>::cell_size() const
  {
    return cell_edges;
  }


  template <int dim>
  const FESystem<dim> &
  GridNodes<dim>::fe() const
  {
    return finite_element;
  }


  template <int dim>
  const DoFHandler<dim> &
  GridNodes<dim>::dof_handler() const
  {
    return dofs;
  }


  template <int dim>
  const Utilities::MPI::Partitioner &
  GridNodes<dim>::partitioner() const
  {
    return *total_mass.get_partitioner();
  }


  template <int dim>
  void
  GridNodes<dim>::sum_grains(
    const std::vector<std::unique_ptr<GrainField<dim>>> &grains)
  {
    total_mass     = 0;
    total_momentum = 0;
    for (const auto &grain : grains)
      {
        const std::vector<unsigned int> &to_grid = grain->local_to_grid();
        const Vector                    &m       = grain->mass();
        const Vector                    &p       = grain->momentum();
        for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
          {
            total_mass.local_element(to_grid[i]) += m.local_element(i);
            total_momentum.local_element(to_grid[i]) += p.local_element(i);
          }
      }
    total_mass.compress(VectorOperation::add);
    total_momentum.compress(VectorOperation::add);
    total_mass.update_ghost_values();
    total_momentum.update_ghost_values();
  }


  template <int dim>
  const typename GridNodes<dim>::Vector &
  GridNodes<dim>::mass() const
  {
    return total_mass;
  }


  template <int dim>
  typename GridNodes<dim>::Vector
  GridNodes<dim>::center_of_mass_velocity() const
  {
    Vector v(total_momentum);
    velocity_from_momentum(total_mass, total_momentum, v);
    return v;
  }


  template class GridNodes<2>;
  template class GridNodes<3>;
} // namespace gmpm
