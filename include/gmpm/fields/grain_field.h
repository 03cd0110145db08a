#ifndef gmpm_fields_grain_field_h
#define gmpm_fields_grain_field_h

#include <gmpm/fields/grid_nodes.h>
#include <gmpm/fields/periodic_nodes.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/parameters/boundary.h>

#include <deal.II/base/geometry_info.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The nodal fields of one grain g (Sections 2 and 3.4: each grain has its
   * own velocity field): lumped mass m_gi (37), momentum m_gi v_gi and
   * internal force on the nodes of the grain's footprint only, so DoFs
   * exist only where the grain is.
   *
   * The footprint is the set of cells that share a vertex with a cell
   * holding a point of the grain (one cell of halo). It is rebuilt only
   * when a point enters a cell outside it. The grain's DoFs are the
   * restriction of the grid-wide FE_Q(1)^dim DoFHandler (GridNodes) to the
   * footprint's nodes, renumbered contiguously per rank: a rebuild costs
   * work and memory proportional to the footprint, not to the grid (a
   * DoFHandler of its own on the whole triangulation would visit every
   * cell of the grid at each rebuild of each grain). A node is owned by
   * the rank that owns it in the grid numbering.
   *
   * Vector entries are addressed by local index (owned entries first, then
   * ghosts); cell_dofs() gives, for a footprint cell, the local index of
   * node k, component c at position k * dim + c. DoFs are numbered node by
   * node, so the component of local index i is i % dim.
   */
  template <int dim>
  class GrainField
  {
  public:
    static constexpr unsigned int n_nodes =
      GeometryInfo<dim>::vertices_per_cell;
    static constexpr unsigned int dofs_per_cell = n_nodes * dim;

    using Vector = LinearAlgebra::distributed::Vector<double>;

    /** A DoF on a wall: local index and boundary id of the side. */
    struct WallDof
    {
      unsigned int dof;
      unsigned int side;
    };

    /**
     * @p with_stress allocates the nodal stress used by bonds,
     * @p with_contact_fields the mass gradient, point volume and mass
     * offset used by contact and by gap walls.
     */
    GrainField(const BackgroundGrid<dim>       &grid,
               const GridNodes<dim>            &grid_nodes,
               const parameters::Boundary<dim> &boundary,
               const bool                       with_stress         = false,
               const bool                       with_contact_fields = true);

    /**
     * Whether the locally owned cell @p active_cell_index is in the
     * footprint.
     */
    bool
    covers(const unsigned int active_cell_index) const;

    /**
     * Rebuild DoFs, vectors, cell tables and wall DoFs for the footprint
     * @p cells: the sorted active cell indices of its locally owned and
     * ghost cells (a ghost cell as its owner sees it). @p grid_to_grain is
     * scratch with one entry per grid-local DoF, all
     * numbers::invalid_unsigned_int on entry and on return. Collective.
     */
    void
    rebuild(const std::vector<unsigned int> &cells,
            std::vector<unsigned int>       &grid_to_grain);

    /** The sorted active cell indices of the locally owned footprint cells. */
    const std::vector<unsigned int> &
    owned_cells() const;

    /**
     * Local indices of the DoFs of a locally owned footprint cell
     * (node-major), or nullptr if the cell is not in the footprint.
     */
    const unsigned int *
    cell_dofs(const unsigned int active_cell_index) const;

    /**
     * Finish a particle-to-grid sum into @p v: add the contributions of
     * other ranks and of periodic images; ghosts are then up to date.
     * Collective.
     */
    void
    assemble(Vector &v) const;

    /** Set every nodal vector to zero before a transfer. */
    void
    zero();

    Vector &
    mass();
    const Vector &
    mass() const;
    Vector &
    momentum();
    const Vector &
    momentum() const;
    Vector &
    force();
    /**
     * sum_p m_p grad_pi at the nodes. Since the nodal density gradient in
     * weak form is int grad(rho) s_i = -sum_p m_p grad_pi, this is -grad
     * rho_g, the grain's outward normal of Eq. (48) (unnormalised). Filled
     * only for contact.
     */
    Vector &
    mass_gradient();
    const Vector &
    mass_gradient() const;
    /** sum_p V_p s_ip, the numerator of Eq. (55). Filled only for contact. */
    Vector &
    point_volume();
    const Vector &
    point_volume() const;
    /**
     * sum_p m_p s_ip (x_p - x_i): divided by the nodal mass, where the
     * grain's material seen by node i lies relative to the node (the gap
     * check of Contact detection). Filled only for contact.
     */
    Vector &
    mass_offset();
    const Vector &
    mass_offset() const;
    /** Cell edge lengths of the grid (m). */
    const Tensor<1, dim> &
    cell_size() const;
    /** Whether the nodal stress is allocated. */
    bool
    has_stress() const;
    /**
     * Row @p d of sum_p m_p s_ip sigma_p at the nodes (divide by the mass
     * for the grain's stress at the node, used in Eq. (12)).
     */
    Vector &
    stress_row(const unsigned int d);
    const Vector &
    stress_row(const unsigned int d) const;
    /** Grid velocity v_gi^0 = momentum / mass, Eq. (36) (lumped). */
    Vector &
    velocity();
    const Vector &
    velocity() const;
    /** Momentum m_gi v_gi^1 at the end of the step, Eq. (47). */
    Vector &
    new_momentum();
    /** Grid velocity v_gi^1 at the end of the step, Eq. (47). */
    Vector &
    new_velocity();
    const Vector &
    new_velocity() const;

    /**
     * Set @p v = @p p / mass on owned and ghost entries (zero where the
     * mass is zero, except on periodic images, which take the velocity of
     * their node); @p p must have up-to-date ghosts. Collective.
     */
    void
    velocity_from_momentum(const Vector &p, Vector &v) const;

    /**
     * Make @p v, set on its locally owned entries, whole: ghosts, and
     * periodic images take the value of their node. Collective.
     */
    void
    distribute(Vector &v) const;

    /**
     * Probing colour of local DoF @p i: the grid node colour
     * (BackgroundGrid::node_colour()) times dim plus the component.
     */
    unsigned int
    dof_colour(const unsigned int i) const;

    /**
     * With uGIMP shape functions: the local index of the first component at
     * the grid node of integer coordinates @p index
     * (BackgroundGrid::node_index()), or numbers::invalid_unsigned_int if
     * the node is not one of the grain's (outside its footprint or the
     * domain).
     */
    unsigned int
    node_dof(const std::array<int, dim> &index) const;

    /** BackgroundGrid::node_index() of the node of local DoF @p i. */
    const std::array<unsigned int, dim> &
    dof_node_index(const unsigned int i) const;

    const std::vector<WallDof> &
    wall_dofs() const;

    /**
     * For each local DoF of the grain (owned and ghost, local index i), the
     * local index of the same node and component in the grid-wide
     * DoFHandler (GridNodes).
     */
    const std::vector<unsigned int> &
    local_to_grid() const;

    /**
     * Call @p action(grid_node, i) for every node where the grain has
     * mass, owned or ghost (periodic images included): grid_node its
     * grid-local node number, i the grain's local index of its first
     * component.
     */
    template <class Action>
    void
    for_each_node_with_mass(const Action &action) const
    {
      const std::vector<unsigned int> &to_grid = local_to_grid();
      const auto                      &m       = mass();
      const unsigned int               n =
        m.locally_owned_size() + m.get_partitioner()->n_ghost_indices();
      for (unsigned int i = 0; i < n; i += dim)
        if (m.local_element(i) > 0)
          action(to_grid[i] / dim, i);
    }

    types::global_dof_index
    n_dofs() const;

    /** Times the footprint was rebuilt. */
    unsigned int
    n_rebuilds() const;

    /** Set the count of rebuilds (resuming from a checkpoint). */
    void
    set_rebuild_count(const unsigned int n);

  private:
    static constexpr unsigned int invalid =
      std::numeric_limits<unsigned int>::max();

    const BackgroundGrid<dim>       &grid;
    const GridNodes<dim>            &grid_nodes;
    const parameters::Boundary<dim> &boundary;

    /** Sorted locally owned footprint cells; block b of cell_dof_table
     *  belongs to footprint_cells[b]. */
    std::vector<unsigned int> footprint_cells;
    std::vector<unsigned int> cell_dof_table;
    std::vector<WallDof>      walls;
    std::vector<unsigned int> grid_index;
    std::vector<unsigned int> colour;
    PeriodicNodes<dim>        periodic_nodes;
    /** node_dof() on the bounding box of the footprint's nodes: its lowest
     *  node, its nodes per direction and their first local DoFs. */
    std::array<int, dim>          node_box_lower;
    std::array<unsigned int, dim> node_box_size;
    std::vector<unsigned int>     node_box_dofs;

    Vector nodal_mass;
    Vector nodal_momentum;
    Vector nodal_force;
    Vector nodal_velocity;
    Vector nodal_mass_gradient;
    Vector nodal_point_volume;
    Vector nodal_mass_offset;
    Vector nodal_new_momentum;
    Vector nodal_new_velocity;
    /** The three vectors above are empty unless this is set. */
    bool with_contact_fields;
    /** Empty unless constructed with_stress. */
    std::vector<Vector>     nodal_stress;
    types::global_dof_index n_global_dofs;
    unsigned int            rebuild_count;
  };


  template <int dim>
  inline const unsigned int *
  GrainField<dim>::cell_dofs(const unsigned int active_cell_index) const
  {
    const auto cell = std::lower_bound(footprint_cells.begin(),
                                       footprint_cells.end(),
                                       active_cell_index);
    if (cell == footprint_cells.end() || *cell != active_cell_index)
      return nullptr;
    return cell_dof_table.data() +
           (cell - footprint_cells.begin()) * dofs_per_cell;
  }


  template <int dim>
  inline unsigned int
  GrainField<dim>::node_dof(const std::array<int, dim> &index) const
  {
    std::size_t entry = 0, stride = 1;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const int i = index[d] - node_box_lower[d];
        if (i < 0 || i >= int(node_box_size[d]))
          return invalid;
        entry += i * stride;
        stride *= node_box_size[d];
      }
    return node_box_dofs[entry];
  }


  template <int dim>
  inline const std::vector<unsigned int> &
  GrainField<dim>::owned_cells() const
  {
    return footprint_cells;
  }


  template <int dim>
  inline bool
  GrainField<dim>::covers(const unsigned int active_cell_index) const
  {
    return cell_dofs(active_cell_index) != nullptr;
  }
} // namespace gmpm

#endif
