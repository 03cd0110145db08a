#ifndef gmpm_fields_grid_nodes_h
#define gmpm_fields_grid_nodes_h

#include <gmpm/fields/periodic_nodes.h>
#include <gmpm/grid/background_grid.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <memory>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  template <int dim>
  class GrainField;

  /**
   * v = p / m entry by entry on owned and ghost entries, zero where m = 0
   * (nodes no point reaches). A nodal velocity is a mass-weighted average
   * of point velocities, so the division is safe for small masses too.
   */
  void
  velocity_from_momentum(const LinearAlgebra::distributed::Vector<double> &m,
                         const LinearAlgebra::distributed::Vector<double> &p,
                         LinearAlgebra::distributed::Vector<double>       &v);

  /**
   * Grid-wide nodal fields summed over all grains: total nodal mass
   * m_i = sum_g m_gi and the centre-of-mass (Fabre-averaged) velocity
   * v_i = sum_g m_gi v_gi / sum_g m_gi, Eqs. (9) and (50). One FE_Q(1)^dim
   * DoFHandler on the whole grid numbers the nodes; grain DoFs map onto it.
   */
  template <int dim>
  class GridNodes
  {
  public:
    using Vector = LinearAlgebra::distributed::Vector<double>;

    explicit GridNodes(const BackgroundGrid<dim> &grid);

    const FESystem<dim> &
    fe() const;
    const DoFHandler<dim> &
    dof_handler() const;
    const Utilities::MPI::Partitioner &
    partitioner() const;

    /** Sum mass and momentum of @p grains into the grid fields. */
    void
    sum_grains(const std::vector<std::unique_ptr<GrainField<dim>>> &grains);

    /** Total nodal mass (the same value in each component's entry). */
    const Vector &
    mass() const;

    /**
     * Grid volume V_i = integral of s_i of each node (the same value in
     * each component's entry), the denominator of Eq. (55); with ghosts.
     */
    const Vector &
    node_volume() const;

    /** Centre-of-mass velocity, Eq. (50); zero where there is no mass. */
    Vector
    center_of_mass_velocity() const;

  private:
    FESystem<dim>      finite_element;
    DoFHandler<dim>    dofs;
    Vector             total_mass;
    Vector             total_momentum;
    Vector             volume;
    PeriodicNodes<dim> periodic_nodes;
  };
} // namespace gmpm

#endif
