#include <gmpm/particles/material_points.h>

#include <deal.II/base/mpi.h>

namespace gmpm
{
  template <int dim>
  MaterialPoints<dim>::MaterialPoints(const BackgroundGrid<dim> &grid,
                                      const unsigned int         n_state)
    : grid(grid)
    , particle_handler(grid.triangulation(),
                       grid.mapping(),
                       PointProperties<dim>::n_properties(n_state))
    , n_lost_local(0)
  {
    particle_handler.signals.particle_lost.connect(
      [this](const typename Particles::ParticleIterator<dim> &,
             const typename Triangulation<dim>::active_cell_iterator &) {
        ++n_lost_local;
      });
  }


  template <int dim>
  void
  MaterialPoints<dim>::seed(const parameters::Grains<dim>   &grains,
                            const parameters::Materials     &materials,
                            const std::vector<unsigned int> &grain_material)
  {
    using PP                   = PointProperties<dim>;
    const unsigned int   k     = grains.points_per_cell;
    const Tensor<1, dim> h     = grid.cell_size();
    unsigned int         n_sub = 1;
    for (unsigned int d = 0; d < dim; ++d)
      n_sub *= k;
    const double point_volume = grid.cell_volume() / n_sub;

    // Reference locations of the k^dim sub-grid points of a cell.
    std::vector<Point<dim>> sub_points(n_sub);
    for (unsigned int s = 0; s < n_sub; ++s)
      {
        unsigned int rest = s;
        for (unsigned int d = 0; d < dim; ++d)
          {
            sub_points[s][d] = (rest % k + 0.5) / k;
            rest /= k;
          }
      }

    struct Seed
    {
      Point<dim>                                        location;
      Point<dim>                                        reference;
      unsigned int                                      grain;
      typename Triangulation<dim>::active_cell_iterator cell;
    };
    // A grain may cross a periodic side: its part outside the domain is
    // seeded at the periodic image.
    const std::vector<Tensor<1, dim>> shifts = grid.periodic_shifts();
    std::vector<Seed>                 seeds;
    // A matrix takes the points no other grain has.
    std::vector<unsigned int> seeding_order;
    for (const bool matrix : {false, true})
      for (unsigned int g = 0; g < grains.grains.size(); ++g)
        if ((grains.grains[g].shape == GrainShape::matrix) == matrix)
          seeding_order.push_back(g);
    for (const auto &cell : grid.triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const Point<dim> corner = cell->vertex(0);
          for (const Point<dim> &ref : sub_points)
            {
              Point<dim> x = corner;
              for (unsigned int d = 0; d < dim; ++d)
                x[d] += ref[d] * h[d];
              bool seeded = false;
              for (const unsigned int g : seeding_order)
                {
                  for (const Tensor<1, dim> &shift : shifts)
                    if (grains.grains[g].contains(x + shift))
                      {
                        seeds.push_back({x, ref, g, cell});
                        seeded = true;
                        break;
                      }
                  if (seeded)
                    break;
                }
            }
        }

    const types::particle_index n_local = seeds.size();
    const MPI_Comm              comm = grid.triangulation().get_communicator();
    const std::vector<types::particle_index> counts =
      Utilities::MPI::all_gather(comm, n_local);
    types::particle_index first = 0;
    for (unsigned int r = 0; r < Utilities::MPI::this_mpi_process(comm); ++r)
      first += counts[r];

    particle_handler.reserve(seeds.size());
    for (types::particle_index i = 0; i < n_local; ++i)
      {
        const Seed              &s = seeds[i];
        Particles::Particle<dim> particle(s.location, s.reference, first + i);
        auto it = particle_handler.insert_particle(particle, s.cell);
        const ArrayView<double>     properties = it->get_properties();
        double                     *p          = properties.data();
        const parameters::Material &material =
          materials.materials[grain_material[s.grain]];
        p[PP::grain]  = s.grain;
        p[PP::mass]   = material.density * point_volume;
        p[PP::volume] = point_volume;
        PP::set_velocity(p,
                         grains.grains[s.grain].initial_velocity(s.location));
        // Unstressed, unstrained, no plastic strain.
        for (unsigned int c = PP::stress; c < properties.size(); ++c)
          p[c] = 0;
      }
    particle_handler.update_cached_numbers();
  }


  template <int dim>
  void
  MaterialPoints<dim>::sort_into_cells()
  {
    particle_handler.sort_particles_into_subdomains_and_cells();
  }


  template <int dim>
  Particles::ParticleHandler<dim> &
  MaterialPoints<dim>::handler()
  {
    return particle_handler;
  }


  template <int dim>
  const Particles::ParticleHandler<dim> &
  MaterialPoints<dim>::handler() const
  {
    return particle_handler;
  }


  template <int dim>
  MPI_Comm
  MaterialPoints<dim>::communicator() const
  {
    return grid.triangulation().get_communicator();
  }


  template <int dim>
  types::particle_index
  MaterialPoints<dim>::n_global_points() const
  {
    return particle_handler.n_global_particles();
  }


  template <int dim>
  types::particle_index
  MaterialPoints<dim>::n_lost_points() const
  {
    return Utilities::MPI::sum(n_lost_local,
                               grid.triangulation().get_communicator());
  }


  template <int dim>
  unsigned int
  MaterialPoints<dim>::n_checkpoint_columns() const
  {
    return 1 + 4 + 2 * dim + particle_handler.n_properties_per_particle();
  }


  template <int dim>
  std::vector<double>
  MaterialPoints<dim>::checkpoint_rows() const
  {
    std::vector<double> rows;
    rows.reserve(particle_handler.n_locally_owned_particles() *
                 n_checkpoint_columns());
    for (const auto &particle : particle_handler)
      {
        rows.push_back(particle.get_id());
        for (const unsigned int c :
             particle.get_surrounding_cell()->id().template to_binary<dim>())
          rows.push_back(c);
        for (unsigned int d = 0; d < dim; ++d)
          rows.push_back(particle.get_location()[d]);
        for (unsigned int d = 0; d < dim; ++d)
          rows.push_back(particle.get_reference_location()[d]);
        for (const double q : particle.get_properties())
          rows.push_back(q);
      }
    return rows;
  }


  template <int dim>
  void
  MaterialPoints<dim>::restore(const std::vector<double>  &rows,
                               const types::particle_index n_lost)
  {
    const std::map<CellId::binary_type, unsigned int> owned =
      grid.owned_cells_by_id();
    particle_handler.clear_particles();
    const unsigned int    n_columns = n_checkpoint_columns();
    const unsigned int    n_rows    = rows.size() / n_columns;
    types::particle_index n_found   = 0;
    for (unsigned int r = 0; r < n_rows; ++r)
      {
        const double       *row = rows.data() + r * n_columns;
        CellId::binary_type id;
        for (unsigned int k = 0; k < id.size(); ++k)
          id[k] = static_cast<unsigned int>(row[1 + k]);
        if (owned.count(id) == 0)
          continue;
        const typename Triangulation<dim>::active_cell_iterator cell =
          grid.triangulation().create_cell_iterator(CellId(id));
        Point<dim> location, reference;
        for (unsigned int d = 0; d < dim; ++d)
          {
            location[d]  = row[5 + d];
            reference[d] = row[5 + dim + d];
          }
        Particles::Particle<dim> particle(
          location, reference, static_cast<types::particle_index>(row[0]));
        auto          it = particle_handler.insert_particle(particle, cell);
        const double *properties = row + 5 + 2 * dim;
        std::copy(properties,
                  properties + particle_handler.n_properties_per_particle(),
                  it->get_properties().begin());
        ++n_found;
      }
    particle_handler.update_cached_numbers();
    const MPI_Comm comm = grid.triangulation().get_communicator();
    AssertThrow(Utilities::MPI::sum(n_found, comm) == n_rows,
                ExcMessage("Only " +
                           std::to_string(Utilities::MPI::sum(n_found, comm)) +
                           " of the checkpoint's " + std::to_string(n_rows) +
                           " points lie in cells of this grid: the "
                           "checkpoint is of another geometry."));
    n_lost_local = Utilities::MPI::this_mpi_process(comm) == 0 ? n_lost : 0;
  }


  template class MaterialPoints<2>;
  template class MaterialPoints<3>;
} // namespace gmpm
