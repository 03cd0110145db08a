#include <gmpm/fields/grain_field.h>

#include <deal.II/dofs/dof_tools.h>

#include <algorithm>

namespace gmpm
{
  template <int dim>
  GrainField<dim>::GrainField(const BackgroundGrid<dim>       &grid,
                              const hp::FECollection<dim>     &fe_collection,
                              const GridNodes<dim>            &grid_nodes,
                              const parameters::Boundary<dim> &boundary,
                              const bool                       with_stress)
    : grid(grid)
    , fe_collection(fe_collection)
    , grid_nodes(grid_nodes)
    , boundary(boundary)
    , dof_handler(grid.triangulation())
    , cell_block(grid.triangulation().n_active_cells(), invalid)
    , nodal_stress(with_stress ? dim : 0)
    , rebuild_count(0)
  {}


  template <int dim>
  void
  GrainField<dim>::rebuild(const std::vector<bool> &occupied)
  {
    ++rebuild_count;
    const auto &fe = fe_collection[0];

    std::fill(cell_block.begin(), cell_block.end(), invalid);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          bool near = false;
          for (const unsigned int c :
               grid.vertex_neighbourhood(cell->active_cell_index()))
            near = near || occupied[c];
          cell->set_active_fe_index(near ? 0 : 1);
        }
    dof_handler.distribute_dofs(fe_collection);

    const IndexSet &owned = dof_handler.locally_owned_dofs();
    IndexSet        relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    const MPI_Comm comm = grid.triangulation().get_communicator();
    nodal_mass.reinit(owned, relevant, comm);
    nodal_momentum.reinit(nodal_mass, true);
    nodal_force.reinit(nodal_mass, true);
    nodal_velocity.reinit(nodal_mass, true);
    nodal_mass_gradient.reinit(nodal_mass, true);
    nodal_point_volume.reinit(nodal_mass, true);
    nodal_new_momentum.reinit(nodal_mass, true);
    nodal_new_velocity.reinit(nodal_mass, true);
    for (Vector &row : nodal_stress)
      row.reinit(nodal_mass, true);
    const Utilities::MPI::Partitioner &partitioner =
      *nodal_mass.get_partitioner();
    periodic_nodes.reinit(grid, dof_handler, partitioner);

    const Utilities::MPI::Partitioner &grid_partitioner =
      grid_nodes.partitioner();

    cell_dof_table.clear();
    walls.clear();
    grid_index.assign(partitioner.locally_owned_size() +
                        partitioner.n_ghost_indices(),
                      invalid);
    colour.assign(grid_index.size(), 0);
    std::vector<types::global_dof_index> dofs(dofs_per_cell);
    std::vector<types::global_dof_index> grid_dofs(dofs_per_cell);
    unsigned int                         n_blocks = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if ((cell->is_locally_owned() || cell->is_ghost()) &&
          cell->active_fe_index() == 0)
        {
          cell->get_dof_indices(dofs);
          const typename DoFHandler<dim>::active_cell_iterator grid_cell(
            &grid.triangulation(),
            cell->level(),
            cell->index(),
            &grid_nodes.dof_handler());
          grid_cell->get_dof_indices(grid_dofs);
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            {
              const unsigned int local = partitioner.global_to_local(dofs[i]);
              grid_index[local] =
                grid_partitioner.global_to_local(grid_dofs[i]);
              const auto [c, k] = fe.system_to_component_index(i);
              colour[local]     = grid.node_colour(cell->vertex(k)) * dim + c;
            }
          if (cell->is_ghost())
            continue;

          cell_block[cell->active_cell_index()] = n_blocks++;
          for (unsigned int k = 0; k < n_nodes; ++k)
            for (unsigned int c = 0; c < dim; ++c)
              {
                const unsigned int i = fe.component_to_system_index(c, k);
                // Vertex DoFs are numbered node by node, so the component
                // of a DoF is its index modulo dim (used by integrators).
                Assert(dofs[i] % dim == c, ExcInternalError());
                cell_dof_table.push_back(partitioner.global_to_local(dofs[i]));
              }

          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f))
              {
                const unsigned int side = cell->face(f)->boundary_id();
                if (boundary.sides[side] == parameters::BoundaryType::open ||
                    boundary.sides[side] == parameters::BoundaryType::periodic)
                  continue;
                for (unsigned int v = 0;
                     v < GeometryInfo<dim>::vertices_per_face;
                     ++v)
                  {
                    const unsigned int k =
                      GeometryInfo<dim>::face_to_cell_vertices(f, v);
                    const unsigned int i =
                      fe.component_to_system_index(side / 2, k);
                    if (owned.is_element(dofs[i]))
                      walls.push_back(
                        {partitioner.global_to_local(dofs[i]), side});
                  }
              }
        }
    std::sort(walls.begin(),
              walls.end(),
              [](const WallDof &a, const WallDof &b) {
                return a.dof < b.dof || (a.dof == b.dof && a.side < b.side);
              });
    walls.erase(std::unique(walls.begin(),
                            walls.end(),
                            [](const WallDof &a, const WallDof &b) {
                              return a.dof == b.dof && a.side == b.side;
                            }),
                walls.end());
  }


  template <int dim>
  void
  GrainField<dim>::distribute(Vector &v) const
  {
    v.update_ghost_values();
    periodic_nodes.unfold(v);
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
    nodal_mass          = 0;
    nodal_momentum      = 0;
    nodal_force         = 0;
    nodal_mass_gradient = 0;
    nodal_point_volume  = 0;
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
    return nodal_mass_gradient;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::mass_gradient() const
  {
    return nodal_mass_gradient;
  }


  template <int dim>
  typename GrainField<dim>::Vector &
  GrainField<dim>::point_volume()
  {
    return nodal_point_volume;
  }


  template <int dim>
  const typename GrainField<dim>::Vector &
  GrainField<dim>::point_volume() const
  {
    return nodal_point_volume;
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
    return dof_handler.n_dofs();
  }


  template <int dim>
  unsigned int
  GrainField<dim>::n_rebuilds() const
  {
    return rebuild_count;
  }


  template class GrainField<2>;
  template class GrainField<3>;
} // namespace gmpm
