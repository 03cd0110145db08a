#ifndef gmpm_grid_background_grid_h
#define gmpm_grid_background_grid_h

#include <gmpm/parameters/geometry.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/mapping_cartesian.h>

#include <array>
#include <map>
#include <mpi.h>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The computation grid of Section 3.1: a uniform Cartesian grid of Q1
   * cells on a p4est-distributed triangulation. Boundary ids follow
   * parameters::Boundary (2d lower side, 2d+1 upper side in direction d).
   *
   * The coarse mesh is the largest power-of-two coarsening of the requested
   * cells, refined globally back to them, so that coarse levels exist for
   * multilevel methods.
   *
   * In a periodic direction the two sides are one: p4est knows the faces
   * match (ghost cells across them), the vertex neighbourhood wraps around,
   * and wrap() maps a position back into the domain.
   */
  template <int dim>
  class BackgroundGrid
  {
  public:
    BackgroundGrid(const parameters::Geometry<dim> &geometry,
                   const MPI_Comm                   communicator,
                   const std::array<bool, dim>     &periodic = {});

    /** Whether direction @p d is periodic. */
    bool
    is_periodic(const unsigned int d) const;

    /**
     * The shifts by whole domain lengths that map the domain onto its
     * periodic images: zero first, then every combination of -L, 0, +L in
     * the periodic directions.
     */
    std::vector<Tensor<1, dim>>
    periodic_shifts() const;

    /** @p x moved by whole domain lengths into [lower, upper) in every
     *  periodic direction. */
    Point<dim>
    wrap(const Point<dim> &x) const;

    /**
     * The side (2d lower, 2d+1 upper) beyond which @p x lies in a
     * direction that is not periodic, the lowest such side if several;
     * numbers::invalid_unsigned_int when @p x is inside the domain there.
     */
    unsigned int
    side_beyond(const Point<dim> &x) const;

    const parallel::distributed::Triangulation<dim> &
    triangulation() const;
    parallel::distributed::Triangulation<dim> &
    triangulation();

    const Mapping<dim> &
    mapping() const;

    /** Cell edge lengths (m). */
    const Tensor<1, dim> &
    cell_size() const;

    /** The smallest cell edge (m). */
    double
    min_cell_size() const;

    /** Volume (area in 2D) of one cell. */
    double
    cell_volume() const;

    /**
     * Active cell indices of the cells that share a vertex with the cell
     * @p active_cell_index (itself included); empty for artificial cells.
     */
    ArrayView<const unsigned int>
    vertex_neighbourhood(const unsigned int active_cell_index) const;

    /** Whether the cell @p active_cell_index is owned by this rank. */
    bool
    is_locally_owned(const unsigned int active_cell_index) const;

    /**
     * The active cell index of each locally owned cell by its CellId, which
     * names a cell on any number of ranks (checkpoints).
     */
    std::map<CellId::binary_type, unsigned int>
    owned_cells_by_id() const;

    /** The shape functions of Geometry. */
    parameters::ShapeFunctions
    shape_functions() const;

    /**
     * Probing colour of the grid node at @p vertex: nodes of one colour
     * are at least s nodes apart in every direction, also across periodic
     * sides, so no node has two of them among the nodes it shares a point
     * with: s = 3 with linear shape functions (Eq. (115) in 2D: 9 colours,
     * 3 per direction), 5 with uGIMP (a point touches 3 nodes per
     * direction). In a periodic direction of s k + r cells there are s + r,
     * the last r nodes before the wrap taking colours of their own.
     */
    unsigned int
    node_colour(const Point<dim> &vertex) const;

    /**
     * Integer coordinates of the grid node at @p vertex: node i along
     * direction d lies at lower + i h_d; in a periodic direction i is taken
     * modulo the number of cells.
     */
    std::array<unsigned int, dim>
    node_index(const Point<dim> &vertex) const;

    /** Cells along direction @p d. */
    unsigned int
    n_cells_along(const unsigned int d) const;

    /** Number of node colours. */
    unsigned int
    n_node_colours() const;

  private:
    /** Node colours along direction @p d. */
    unsigned int
    n_node_colours(const unsigned int d) const;

    parallel::distributed::Triangulation<dim> tria;
    MappingCartesian<dim>                     cartesian_mapping;
    Tensor<1, dim>                            h;
    Point<dim>                                lower;
    Point<dim>                                upper;
    std::array<bool, dim>                     periodic;
    std::array<unsigned int, dim>             n_cells;
    parameters::ShapeFunctions                shapes;
    /** s of node_colour(). */
    unsigned int colour_spacing;

    /** Compressed rows of vertex_neighbourhood(). */
    std::vector<unsigned int> neighbourhood_start;
    std::vector<unsigned int> neighbourhood;
    std::vector<bool>         locally_owned;
  };
} // namespace gmpm

#endif
