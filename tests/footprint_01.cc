// Grain footprints (fields/footprints, GrainField::rebuild): after each
// rebuild a grain covers exactly the locally owned cells that share a
// vertex with a cell holding one of its points (found here by brute force
// from the cells of all points of all ranks, wrapping in the periodic
// direction), its
// number of DoFs is dim times the number of distinct nodes of those cells
// (periodic images count as nodes of their own), its wall DoFs are the
// normal components of the footprint nodes on the wall sides, and the
// nodal mass equals the particle mass to round-off. Checked for a disk and
// a box, then again after the disk has moved up across the periodic top
// side and a rebuild; the same on one and two ranks.
//@ label debug

#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/particle_grid_transfer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "tests.h"

namespace
{
  constexpr int dim = 2;
  using Grains      = std::vector<std::unique_ptr<gmpm::GrainField<dim>>>;

  // Grid of 12 x 10 cells on the unit square, periodic in y.
  constexpr int nx = 12, ny = 10;

  std::array<int, dim>
  cell_of(const Point<dim> &x)
  {
    return {
      {std::min(int(x[0] * nx), nx - 1), std::min(int(x[1] * ny), ny - 1)}};
  }


  void
  check_footprints(const gmpm::BackgroundGrid<dim> &grid,
                   const gmpm::MaterialPoints<dim> &points,
                   const Grains                    &grains,
                   const MPI_Comm                   comm)
  {
    using PP = gmpm::PointProperties<dim>;
    // Occupied cells of every grain on every rank.
    std::vector<std::set<std::array<int, dim>>> occupied(grains.size());
    std::vector<double>                         local_cells;
    for (const auto &particle : points.handler())
      {
        const auto c = cell_of(particle.get_surrounding_cell()->center());
        local_cells.push_back(particle.get_properties()[PP::grain]);
        local_cells.push_back(c[0]);
        local_cells.push_back(c[1]);
      }
    for (const auto &rank_cells : Utilities::MPI::all_gather(comm, local_cells))
      for (unsigned int q = 0; q < rank_cells.size(); q += 3)
        occupied[static_cast<unsigned int>(rank_cells[q])].insert(
          std::array<int, dim>{
            {int(rank_cells[q + 1]), int(rank_cells[q + 2])}});

    unsigned int wrong_cover = 0;
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        std::vector<double> nodes, wall_nodes;
        for (const auto &cell : grid.triangulation().active_cell_iterators())
          {
            if (!cell->is_locally_owned())
              continue;
            const auto c    = cell_of(cell->center());
            bool       near = false;
            for (int di = -1; di <= 1; ++di)
              for (int dj = -1; dj <= 1; ++dj)
                near = near || occupied[g].count(std::array<int, dim>{
                                 {c[0] + di, (c[1] + dj + ny) % ny}}) > 0;
            if (near != grains[g]->covers(cell->active_cell_index()))
              ++wrong_cover;
            if (!near)
              continue;
            for (const unsigned int v : cell->vertex_indices())
              {
                const int i = int(std::lround(cell->vertex(v)[0] * nx));
                const int j = int(std::lround(cell->vertex(v)[1] * ny));
                nodes.push_back(i * (ny + 1) + j);
                // Left and right sides are walls: their x components.
                if (i == 0 || i == nx)
                  wall_nodes.push_back(i * (ny + 1) + j);
              }
          }
        std::set<double> all_nodes, all_walls;
        for (const auto &n : Utilities::MPI::all_gather(comm, nodes))
          all_nodes.insert(n.begin(), n.end());
        for (const auto &n : Utilities::MPI::all_gather(comm, wall_nodes))
          all_walls.insert(n.begin(), n.end());
        const unsigned int n_walls = Utilities::MPI::sum(
          static_cast<unsigned int>(grains[g]->wall_dofs().size()), comm);
        deallog << "grain " << g << ": " << grains[g]->n_dofs()
                << " DoFs, dim x footprint nodes: "
                << check(grains[g]->n_dofs() == dim * all_nodes.size())
                << ", wall DoFs " << n_walls << " = footprint nodes on walls: "
                << check(n_walls == all_walls.size()) << std::endl;
      }
    deallog << "covered cells equal the brute-force footprint: "
            << check(Utilities::MPI::sum(wrong_cover, comm) == 0) << std::endl;
  }


  void
  check_mass(gmpm::ParticleGridTransfer<dim> &transfer,
             const gmpm::MaterialPoints<dim> &points,
             Grains                          &grains,
             const MPI_Comm                   comm)
  {
    using PP = gmpm::PointProperties<dim>;
    transfer.particles_to_grid(
      grains, gmpm::ParticleGridTransfer<dim>::ContactFields::none);
    double nodal_mass = 0, point_mass = 0;
    for (const auto &grain : grains)
      for (unsigned int i = 0; i < grain->mass().locally_owned_size(); i += dim)
        nodal_mass += grain->mass().local_element(i);
    for (const auto &particle : points.handler())
      point_mass += particle.get_properties()[PP::mass];
    nodal_mass = Utilities::MPI::sum(nodal_mass, comm);
    point_mass = Utilities::MPI::sum(point_mass, comm);
    deallog << "nodal mass equals particle mass to 1e-14: "
            << check(std::abs(nodal_mass - point_mass) < 1e-14 * point_mass)
            << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  using PP            = gmpm::PointProperties<dim>;
  const MPI_Comm comm = MPI_COMM_WORLD;

  write_file("footprint_01.prm", R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 12, 10
end
subsection Boundary
  set Bottom = periodic
  set Top = periodic
end
subsection Materials
  subsection Material 1
    set Name = m
    set Density = 1500
  end
end
subsection Grains
  set Number of grains = 2
  set Points per cell = 3
  subsection Grain 1
    set Center = 0.4, 0.7
    set Radius = 0.2
    set Material = m
  end
  subsection Grain 2
    set Shape = box
    set Lower corner = 0, 0.05
    set Upper corner = 0.15, 0.45
    set Material = m
  end
end
)");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("footprint_01.prm");

  gmpm::BackgroundGrid<dim> grid(prm.geometry,
                                 comm,
                                 prm.boundary.periodic_directions());
  gmpm::GridNodes<dim>      nodes(grid);
  const auto materials = gmpm::create_material_models<dim>(prm.materials);
  gmpm::MaterialPoints<dim> points(grid,
                                   gmpm::n_state_variables(materials,
                                                           prm.grain_material));
  points.seed(prm.grains, prm.materials, prm.grain_material);
  Grains grains;
  for (unsigned int g = 0; g < 2; ++g)
    grains.push_back(
      std::make_unique<gmpm::GrainField<dim>>(grid, nodes, prm.boundary));
  gmpm::ParticleGridTransfer<dim> transfer(
    grid, nodes, points, materials, prm.grain_material);

  transfer.locate(grains);
  deallog << "seeded" << std::endl;
  check_footprints(grid, points, grains, comm);
  check_mass(transfer, points, grains, comm);

  // Move the disk up by 0.23 in ten steps of less than a cell (as a time
  // step would): its top crosses the periodic side.
  const auto n_points = points.n_global_points();
  for (unsigned int step = 0; step < 10; ++step)
    {
      for (auto &particle : points.handler())
        if (particle.get_properties()[PP::grain] == 0)
          {
            Point<dim> x = particle.get_location();
            x[1] += 0.023;
            particle.set_location(grid.wrap(x));
          }
      points.sort_into_cells();
    }
  deallog << "no point lost: " << check(points.n_global_points() == n_points)
          << std::endl;
  const unsigned int rebuilds_before = grains[0]->n_rebuilds();
  transfer.locate(grains);
  deallog << "moved across the periodic side; disk rebuilt: "
          << check(grains[0]->n_rebuilds() == rebuilds_before + 1)
          << ", box kept: " << check(grains[1]->n_rebuilds() == 1) << std::endl;
  check_footprints(grid, points, grains, comm);
  check_mass(transfer, points, grains, comm);
}
