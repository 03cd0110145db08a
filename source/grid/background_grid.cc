#include <gmpm/grid/background_grid.h>
#include <gmpm/parameters/boundary.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace gmpm
{
  template <int dim>
  BackgroundGrid<dim>::BackgroundGrid(const parameters::Geometry<dim> &geometry,
                                      const MPI_Comm               communicator,
                                      const std::array<bool, dim> &periodic)
    : tria(communicator)
    , h(geometry.cell_size())
    , lower(geometry.lower_corner)
    , upper(geometry.upper_corner)
    , periodic(periodic)
    , n_cells(geometry.n_cells)
    , shapes(geometry.shape_functions)
    , colour_spacing(shapes == parameters::ShapeFunctions::linear ? 3 : 5)
  {
    unsigned int n_refinements = 0;
    while (true)
      {
        bool divisible = true;
        for (unsigned int d = 0; d < dim; ++d)
          divisible =
            divisible && geometry.n_cells[d] % (1u << (n_refinements + 1)) == 0;
        if (!divisible)
          break;
        ++n_refinements;
      }
    std::vector<unsigned int> repetitions(dim);
    for (unsigned int d = 0; d < dim; ++d)
      repetitions[d] = geometry.n_cells[d] >> n_refinements;
    GridGenerator::subdivided_hyper_rectangle(
      tria, repetitions, geometry.lower_corner, geometry.upper_corner, true);
    std::vector<GridTools::PeriodicFacePair<
      typename parallel::distributed::Triangulation<dim>::cell_iterator>>
      matched_faces;
    for (unsigned int d = 0; d < dim; ++d)
      if (periodic[d])
        GridTools::collect_periodic_faces(
          tria, 2 * d, 2 * d + 1, d, matched_faces);
    if (!matched_faces.empty())
      tria.add_periodicity(matched_faces);
    tria.refine_global(n_refinements);

    // Vertices are identified by their grid coordinates, wrapped in the
    // periodic directions, so that neighbourhoods extend across them.
    auto vertex_key = [&](const Point<dim> &x) {
      unsigned long key = 0, stride = 1;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const unsigned long n = geometry.n_cells[d];
          unsigned long       i = std::lround((x[d] - lower[d]) / h[d]);
          if (periodic[d])
            i %= n;
          key += i * stride;
          stride *= n + 1;
        }
      return key;
    };

    std::vector<typename Triangulation<dim>::active_cell_iterator> cells(
      tria.n_active_cells());
    std::unordered_map<unsigned long, std::vector<unsigned int>>
      cells_at_vertex;
    for (const auto &cell : tria.active_cell_iterators())
      {
        cells[cell->active_cell_index()] = cell;
        if (!cell->is_artificial())
          for (const unsigned int v : cell->vertex_indices())
            cells_at_vertex[vertex_key(cell->vertex(v))].push_back(
              cell->active_cell_index());
      }
    neighbourhood_start.assign(1, 0);
    locally_owned.assign(cells.size(), false);
    for (const auto &cell : cells)
      {
        locally_owned[cell->active_cell_index()] = cell->is_locally_owned();
        std::vector<unsigned int> near;
        if (!cell->is_artificial())
          for (const unsigned int v : cell->vertex_indices())
            for (const unsigned int c :
                 cells_at_vertex[vertex_key(cell->vertex(v))])
              near.push_back(c);
        std::sort(near.begin(), near.end());
        near.erase(std::unique(near.begin(), near.end()), near.end());
        neighbourhood.insert(neighbourhood.end(), near.begin(), near.end());
        neighbourhood_start.push_back(neighbourhood.size());
      }
  }


  template <int dim>
  ArrayView<const unsigned int>
  BackgroundGrid<dim>::vertex_neighbourhood(
    const unsigned int active_cell_index) const
  {
    return make_array_view(neighbourhood.data() +
                             neighbourhood_start[active_cell_index],
                           neighbourhood.data() +
                             neighbourhood_start[active_cell_index + 1]);
  }


  template <int dim>
  std::map<CellId::binary_type, unsigned int>
  BackgroundGrid<dim>::owned_cells_by_id() const
  {
    std::map<CellId::binary_type, unsigned int> owned;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        owned.emplace(cell->id().template to_binary<dim>(),
                      cell->active_cell_index());
    return owned;
  }


  template <int dim>
  bool
  BackgroundGrid<dim>::is_locally_owned(
    const unsigned int active_cell_index) const
  {
    return locally_owned[active_cell_index];
  }


  template <int dim>
  bool
  BackgroundGrid<dim>::is_periodic(const unsigned int d) const
  {
    return periodic[d];
  }


  template <int dim>
  std::vector<Tensor<1, dim>>
  BackgroundGrid<dim>::periodic_shifts() const
  {
    return parameters::periodic_shifts<dim>(upper - lower, periodic);
  }


  template <int dim>
  Point<dim>
  BackgroundGrid<dim>::wrap(const Point<dim> &x) const
  {
    Point<dim> y = x;
    for (unsigned int d = 0; d < dim; ++d)
      if (periodic[d])
        {
          const double length = upper[d] - lower[d];
          y[d] -= length * std::floor((y[d] - lower[d]) / length);
          if (y[d] >= upper[d])
            y[d] = lower[d];
        }
    return y;
  }


  template <int dim>
  unsigned int
  BackgroundGrid<dim>::side_beyond(const Point<dim> &x) const
  {
    for (unsigned int d = 0; d < dim; ++d)
      if (!periodic[d])
        {
          if (x[d] < lower[d])
            return 2 * d;
          if (x[d] > upper[d])
            return 2 * d + 1;
        }
    return numbers::invalid_unsigned_int;
  }


  template <int dim>
  const parallel::distributed::Triangulation<dim> &
  BackgroundGrid<dim>::triangulation() const
  {
    return tria;
  }


  template <int dim>
  parallel::distributed::Triangulation<dim> &
  BackgroundGrid<dim>::triangulation()
  {
    return tria;
  }


  template <int dim>
  const Mapping<dim> &
  BackgroundGrid<dim>::mapping() const
  {
    return cartesian_mapping;
  }


  template <int dim>
  const Tensor<1, dim> &
  BackgroundGrid<dim>::cell_size() const
  {
    return h;
  }


  template <int dim>
  double
  BackgroundGrid<dim>::min_cell_size() const
  {
    double dx = h[0];
    for (unsigned int d = 1; d < dim; ++d)
      dx = std::min(dx, h[d]);
    return dx;
  }


  template <int dim>
  double
  BackgroundGrid<dim>::cell_volume() const
  {
    double v = 1;
    for (unsigned int d = 0; d < dim; ++d)
      v *= h[d];
    return v;
  }


  template <int dim>
  unsigned int
  BackgroundGrid<dim>::n_node_colours(const unsigned int d) const
  {
    // Periodic: the colours i % s repeat along the cycle only if s divides
    // it; the r = n % s nodes before the wrap take colours of their own.
    const unsigned int s = colour_spacing;
    return periodic[d] ? s + n_cells[d] % s : s;
  }


  template <int dim>
  parameters::ShapeFunctions
  BackgroundGrid<dim>::shape_functions() const
  {
    return shapes;
  }


  template <int dim>
  unsigned int
  BackgroundGrid<dim>::n_node_colours() const
  {
    unsigned int n = 1;
    for (unsigned int d = 0; d < dim; ++d)
      n *= n_node_colours(d);
    return n;
  }


  template <int dim>
  std::array<unsigned int, dim>
  BackgroundGrid<dim>::node_index(const Point<dim> &vertex) const
  {
    std::array<unsigned int, dim> index;
    for (unsigned int d = 0; d < dim; ++d)
      {
        index[d] = std::lround((vertex[d] - lower[d]) / h[d]);
        if (periodic[d])
          index[d] %= n_cells[d];
      }
    return index;
  }


  template <int dim>
  unsigned int
  BackgroundGrid<dim>::n_cells_along(const unsigned int d) const
  {
    return n_cells[d];
  }


  template <int dim>
  unsigned int
  BackgroundGrid<dim>::node_colour(const Point<dim> &vertex) const
  {
    const std::array<unsigned int, dim> index  = node_index(vertex);
    unsigned int                        colour = 0, stride = 1;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const unsigned int i = index[d];
        // Across a periodic side node n - 1 neighbours node 0: with n = sk
        // + r, the last r nodes take colours s, ..., s - 1 + r, so that
        // nodes of one colour stay s apart around the cycle.
        const unsigned int s = colour_spacing;
        const unsigned int r = n_node_colours(d) - s;
        const unsigned int c =
          (r > 0 && i + r >= n_cells[d]) ? s + (i + r - n_cells[d]) : i % s;
        colour += c * stride;
        stride *= n_node_colours(d);
      }
    return colour;
  }


  template class BackgroundGrid<2>;
  template class BackgroundGrid<3>;
} // namespace gmpm
