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
    : finite_element(FE_Q<dim>(1), dim)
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
  }


  template <int dim>
  const typename GridNodes<dim>::Vector &
  GridNodes<dim>::node_volume() const
  {
    return volume;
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
