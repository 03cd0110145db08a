#ifndef gmpm_grid_background_grid_h
#define gmpm_grid_background_grid_h

#include <gmpm/parameters/geometry.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/point.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/mapping_cartesian.h>

#include <mpi.h>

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
   */
  template <int dim>
  class BackgroundGrid
  {
  public:
    BackgroundGrid(const parameters::Geometry<dim> &geometry,
                   const MPI_Comm                   communicator);

    const parallel::distributed::Triangulation<dim> &
    triangulation() const;
    parallel::distributed::Triangulation<dim> &
    triangulation();

    const Mapping<dim> &
    mapping() const;

    /** Cell edge lengths (m). */
    const Tensor<1, dim> &
    cell_size() const;

    /** Volume (area in 2D) of one cell. */
    double
    cell_volume() const;

    /**
     * Active cell indices of the cells that share a vertex with the cell
     * @p active_cell_index (itself included); empty for artificial cells.
     */
    ArrayView<const unsigned int>
    vertex_neighbourhood(const unsigned int active_cell_index) const;

  private:
    parallel::distributed::Triangulation<dim> tria;
    MappingCartesian<dim>                     cartesian_mapping;
    Tensor<1, dim>                            h;

    /** Compressed rows of vertex_neighbourhood(). */
    std::vector<unsigned int> neighbourhood_start;
    std::vector<unsigned int> neighbourhood;
  };
} // namespace gmpm

#endif
