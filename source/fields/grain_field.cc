#include <gmpm/fields/grain_field.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <map>
#include <memory>

namespace gmpm
{
  template <int dim>
  GrainField<dim>::GrainField(const BackgroundGrid<dim>       &grid,
                              const GridNodes<dim>            &grid_nodes,
                              const parameters::Boundary<dim> &boundary,
                              const bool                       with_stress,
                              const bool with_contact_fields)
    : grid(grid)
    , grid_nodes(grid_nodes)
    , boundary(boundary)
    , with_contact_fields(with_contact_fields)
    , nodal_stress(with_stress ? dim : 0)
    , n_global_dofs(0)
    , rebuild_count(0)
  {}


  template <int dim>
  void
  GrainField<dim>::rebuild(const std::vector<unsigned int> &cells,
                           std::vector<unsigned int>       &grid_to_grain)
  {
    ++rebuild_count;
    const MPI_Comm     comm    = grid.triangulation().get_communicator();
    const unsigned int my_rank = Utilities::MPI::this_mpi_process(comm);

    // The footprint's grid nodes, split by the grid's ownership; each node
    // is marked in grid_to_grain when first seen.
    std::vector<unsigned int> owned_nodes, ghost_nodes;
    for (const unsigned int cell : cells)
      for (unsigned int k = 0; k < n_nodes; ++k)
        {
          const unsigned int node = grid_nodes.cell_nodes(cell)[k];
          if (grid_to_grain[node * dim] != invalid)
            continue;
          grid_to_grain[node * dim] = 0;
          (grid_nodes.node_owner(node) == my_rank ? owned_nodes : ghost_nodes)
            .push_back(node);
        }
    std::sort(owned_nodes.begin(), owned_nodes.end());

    const std::vector<types::global_dof_index> owned_per_rank =
      Utilities::MPI::all_gather(comm,
                                 types::global_dof_index(owned_nodes.size() *
                                                         dim));
    types::global_dof_index offset = 0;
    for (unsigned int rank = 0; rank < my_rank; ++rank)
      offset += owned_per_rank[rank];
    n_global_dofs = 0;
    for (const types::global_dof_index n : owned_per_rank)
      n_global_dofs += n;
    for (unsigned int j = 0; j < owned_nodes.size(); ++j)
      grid_to_grain[owned_nodes[j] * dim] = j * dim;

    // Global indices of the ghost nodes, from their owners.
    std::vector<std::pair<types::global_dof_index, unsigned int>> ghosts;
    if (Utilities::MPI::n_mpi_processes(comm) > 1)
      {
        std::map<unsigned int, std::vector<types::global_dof_index>> requests;
        std::map<unsigned int, std::vector<unsigned int>> requested_nodes;
        for (const unsigned int node : ghost_nodes)
          {
            const unsigned int owner = grid_nodes.node_owner(node);
            requests[owner].push_back(grid_nodes.node_global_index(node));
            requested_nodes[owner].push_back(node);
          }
        std::map<unsigned int, std::vector<types::global_dof_index>> answers;
        for (const auto &[rank, global_nodes] :
             Utilities::MPI::some_to_some(comm, requests))
          for (const types::global_dof_index global_node : global_nodes)
            {
              const unsigned int node =
                grid_nodes.partitioner().global_to_local(global_node * dim) /
                dim;
              Assert(grid_nodes.node_owner(node) == my_rank &&
                       grid_to_grain[node * dim] != invalid,
                     ExcInternalError());
              answers[rank].push_back(offset + grid_to_grain[node * dim]);
            }
        for (const auto &[rank, global_dofs] :
             Utilities::MPI::some_to_some(comm, answers))
          for (unsigned int q = 0; q < global_dofs.size(); ++q)
            ghosts.emplace_back(global_dofs[q], requested_nodes[rank][q]);
        std::sort(ghosts.begin(), ghosts.end());
      }

    IndexSet owned(n_global_dofs), ghost_dofs(n_global_dofs);
    owned.add_range(offset, offset + owned_nodes.size() * dim);
    for (const auto &[global, node] : ghosts)
      ghost_dofs.add_range(global, global + dim);
    const auto partitioner =
      std::make_shared<const Utilities::MPI::Partitioner>(owned,
                                                          ghost_dofs,
                                                          comm);
    nodal_mass.reinit(partitioner);
    nodal_momentum.reinit(nodal_mass, true);
    nodal_force.reinit(nodal_mass, true);
    nodal_velocity.reinit(nodal_mass, true);
    if (with_contact_fields)
      {
        nodal_mass_gradient.reinit(nodal_mass, true);
        nodal_point_volume.reinit(nodal_mass, true);
        nodal_mass_offset.reinit(nodal_mass, true);
      }
    nodal_new_momentum.reinit(nodal_mass, true);
    nodal_new_velocity.reinit(nodal_mass, true);
    for (Vector &row : nodal_stress)
      row.reinit(nodal_mass, true);

    // Local node j (owned nodes, then ghosts in the partitioner's order)
    // holds the local DoFs j * dim + c.
    std::vector<unsigned int> nodes = owned_nodes;
    for (const auto &[global, node] : ghosts)
      nodes.push_back(node);
    grid_index.resize(nodes.size() * dim);
    colour.resize(nodes.size() * dim);
    for (unsigned int j = 0; j < nodes.size(); ++j)
      for (unsigned int c = 0; c < dim; ++c)
        {
          grid_index[j * dim + c]           = nodes[j] * dim + c;
          grid_to_grain[nodes[j] * dim + c] = j * dim + c;
          colour[j * dim + c] = grid_nodes.node_colour(nodes[j]) * dim + c;
        }

    node_box_dofs.clear();
    node_box_size.fill(0);
    if (grid.shape_functions() == parameters::ShapeFunctions::uniform_gimp &&
        !nodes.empty())
      {
        std::array<int, dim> upper;
        for (unsigned int d = 0; d < dim; ++d)
          {
            node_box_lower[d] = std::numeric_limits<int>::max();
            upper[d]          = std::numeric_limits<int>::min();
          }
        for (const unsigned int node : nodes)
          for (unsigned int d = 0; d < dim; ++d)
            {
              const int i       = grid_nodes.node_index(node)[d];
              node_box_lower[d] = std::min(node_box_lower[d], i);
              upper[d]          = std::max(upper[d], i);
            }
        std::size_t n = 1;
        for (unsigned int d = 0; d < dim; ++d)
          {
            node_box_size[d] = upper[d] - node_box_lower[d] + 1;
            n *= node_box_size[d];
          }
        node_box_dofs.assign(n, invalid);
        for (unsigned int j = 0; j < nodes.size(); ++j)
          {
            std::size_t entry = 0, stride = 1;
            for (unsigned int d = 0; d < dim; ++d)
              {
                entry +=
                  (grid_nodes.node_index(nodes[j])[d] - node_box_lower[d]) *
                  stride;
                stride *= node_box_size[d];
              }
            node_box_dofs[entry] = j * dim;
          }
      }

    footprint_cells.clear();
    cell_dof_table.clear();
    for (const unsigned int cell : cells)
      if (grid.is_locally_owned(cell))
        {
          footprint_cells.push_back(cell);
          for (unsigned int k = 0; k < n_nodes; ++k)
            for (unsigned int c = 0; c < dim; ++c)
              cell_dof_table.push_back(
                grid_to_grain[grid_nodes.cell_nodes(cell)[k] * dim + c]);
        }

    // A wall acts on the normal component of the owned nodes on its side;
    // the list is sorted by DoF, then side.
    walls.clear();
    for (unsigned int j = 0; j < owned_nodes.size(); ++j)
      for (unsigned int side = 0; side < 2 * dim; ++side)
        if ((grid_nodes.node_sides(owned_nodes[j]) & (1u << side)) != 0 &&
            boundary.is_wall(side))
          walls.push_back({j * dim + side / 2, side});

    periodic_nodes.reinit(grid_nodes.periodic(),
                          grid_index,
                          grid_to_grain,
                          *partitioner);

    for (const unsigned int node : nodes)
      for (unsigned int c = 0; c < dim; ++c)
        grid_to_grain[node * dim + c] = invalid;
  }


  template <int dim>
  void
  GrainField<dim>::distribute(Vector &v) const
  {
    v.update_ghost_values();
    periodic_nodes.unfold(v);
  }


  template <int dim>
  const std::array<unsigned int, dim> &
  GrainField<dim>::dof_node_index(const unsigned int i) const
  {
    return grid_nodes.node_index(grid_index[i] / dim);
  }


  template <int dim>
  unsigned int
  GrainField<dim>::dof_colour(const unsigned int i) const
  {
    return colour[i];
  }


  template <int dim>
  void
  GrainField<dim>::assemble(Vector &v) const
  {
    v.compress(VectorOperation::add);
    periodic_nodes.fold(v);
  }


  template <int dim>
  void
  GrainField<dim>::zero()
  {
    nodal_mass     = 0;
    nodal_momentum = 0;
    nodal_force    = 0;
    if (with_contact_fields)
      {
        nodal_mass_gradient = 0;
        nodal_point_volume  = 0;
        nodal_mass_offset   = 0;
      }
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::mass()
  {
    return nodal_mass;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::mass() const
  {
    return nodal_mass;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::momentum()
  {
    return nodal_momentum;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::momentum() const
  {
    return nodal_momentum;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::force()
  {
    return nodal_force;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::mass_gradient()
  {
    Assert(with_contact_fields,
           ExcMessage("constructed without contact fields"));
    return nodal_mass_gradient;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::mass_gradient() const
  {
    Assert(with_contact_fields,
           ExcMessage("constructed without contact fields"));
    return nodal_mass_gradient;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::point_volume()
  {
    Assert(with_contact_fields,
           ExcMessage("constructed without contact fields"));
    return nodal_point_volume;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::point_volume() const
  {
    Assert(with_contact_fields,
           ExcMessage("constructed without contact fields"));
    return nodal_point_volume;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::mass_offset()
  {
    Assert(with_contact_fields,
           ExcMessage("constructed without contact fields"));
    return nodal_mass_offset;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::mass_offset() const
  {
    Assert(with_contact_fields,
           ExcMessage("constructed without contact fields"));
    return nodal_mass_offset;
  }


  template <int dim>
  const Tensor<1, dim> &
  GrainField<dim>::cell_size() const
  {
    return grid.cell_size();
  }


  template <int dim>
  bool
  GrainField<dim>::has_stress() const
  {
    return !nodal_stress.empty();
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::stress_row(const unsigned int d)
  {
    return nodal_stress[d];
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::stress_row(const unsigned int d) const
  {
    return nodal_stress[d];
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::velocity()
  {
    return nodal_velocity;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::velocity() const
  {
    return nodal_velocity;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::new_momentum()
  {
    return nodal_new_momentum;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::new_velocity()
  {
    return nodal_new_velocity;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::new_velocity() const
  {
    return nodal_new_velocity;
  }


  template <int dim>
  void
  GrainField<dim>::velocity_from_momentum(const Vector &p, Vector &v) const
  {
    gmpm::velocity_from_momentum(nodal_mass, p, v);
    periodic_nodes.unfold(v);
  }


  template <int dim>
  const std::vector<typename GrainField<dim>::WallDof> &
  GrainField<dim>::wall_dofs() const
  {
    return walls;
  }


  template <int dim>
  const std::vector<unsigned int> &
  GrainField<dim>::local_to_grid() const
  {
    return grid_index;
  }


  template <int dim>
  types::global_dof_index
  GrainField<dim>::n_dofs() const
  {
    return n_global_dofs;
  }


  template <int dim>
  unsigned int
  GrainField<dim>::n_rebuilds() const
  {
    return rebuild_count;
  }


  template <int dim>
  void
  GrainField<dim>::set_rebuild_count(const unsigned int n)
  {
    rebuild_count = n;
  }


  template class GrainField<2>;
  template class GrainField<3>;
} // namespace gmpm
