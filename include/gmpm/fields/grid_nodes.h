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

    /**
     * Grid-local node indices of the vertices of the locally owned or ghost
     * cell @p active_cell_index, in vertex order. A local node n holds the
     * local DoFs n * dim + c, c = 0..dim-1.
     */
    const unsigned int *
    cell_nodes(const unsigned int active_cell_index) const;

    /** Owned and ghost nodes; owned ones come first. */
    unsigned int
    n_local_nodes() const;

    /** Probing colour (BackgroundGrid::node_colour()) of a local node. */
    unsigned int
    node_colour(const unsigned int node) const;

    /** BackgroundGrid::node_index() of a local node. */
    const std::array<unsigned int, dim> &
    node_index(const unsigned int node) const;

    /** Bit s is set if the local node lies on side s of the domain. */
    unsigned int
    node_sides(const unsigned int node) const;

    /** The rank that owns a local node. */
    unsigned int
    node_owner(const unsigned int node) const;

    /** Global index of a local node (its global DoF of component 0 / dim). */
    types::global_dof_index
    node_global_index(const unsigned int node) const;

    /** The periodic (image, lower node) pairs of the grid's DoFs. */
    const PeriodicNodes<dim> &
    periodic() const;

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

    /** Cell edge lengths of the grid (m). */
    const Tensor<1, dim> &
    cell_size() const;

    /** Centre-of-mass velocity, Eq. (50); zero where there is no mass. */
    Vector
    center_of_mass_velocity() const;

  private:
    Tensor<1, dim>     cell_edges;
    FESystem<dim>      finite_element;
    DoFHandler<dim>    dofs;
    Vector             total_mass;
    Vector             total_momentum;
    Vector             volume;
    PeriodicNodes<dim> periodic_nodes;

    std::vector<unsigned int>                  cell_node_table;
    std::vector<unsigned int>                  colour;
    std::vector<std::array<unsigned int, dim>> index;
    std::vector<unsigned int>                  sides;
    std::vector<unsigned int>                  owner;
  };
} // namespace gmpm

#endif
