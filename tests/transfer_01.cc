// Particle -> grid transfer, Eqs. (36)-(37): the lumped nodal masses and
// momenta of all grains sum to the particles' total mass and momentum to
// round-off, and the grid kinetic energy does not exceed the particles'.
// The contact fields: nodal point volumes sum to the particle volume, and
// the nodal mass gradients (48) sum to zero (partition of unity).
// Two grains (a disk and a box) with random particle velocities; with
// linear shape functions, then with uGIMP (Geometry/Shape functions), the
// box reaching the right side of the domain and its points in the last
// column of cells moved to within a third of their half-width of it, so
// that their domains reach beyond the last node and the shape functions
// left are renormalised.
//@ label debug

#include <gmpm/diagnostics/energy.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/particle_grid_transfer.h>

#include <random>

#include "tests.h"

void
test(const std::string &shapes)
{
  constexpr int dim   = 2;
  using PP            = gmpm::PointProperties<dim>;
  const MPI_Comm comm = MPI_COMM_WORLD;
  const bool     gimp = shapes == "uGIMP";

  write_file("transfer_01.prm",
             R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 12, 10
  set Shape functions = )" +
               shapes + R"(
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
    set Center = 0.3, 0.4
    set Radius = 0.21
    set Material = m
  end
  subsection Grain 2
    set Shape = box
    set Lower corner = 0.55, 0.2
    set Upper corner = )" +
               std::string(gimp ? "1" : "0.93") + R"(, 0.85
    set Material = m
  end
end
)");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("transfer_01.prm");

  gmpm::BackgroundGrid<dim> grid(prm.geometry, comm);
  gmpm::GridNodes<dim>      nodes(grid);
  const auto materials = gmpm::create_material_models<dim>(prm.materials);
  gmpm::MaterialPoints<dim> points(grid,
                                   gmpm::n_state_variables(materials,
                                                           prm.grain_material));
  points.seed(prm.grains, prm.materials, prm.grain_material);
  std::vector<std::unique_ptr<gmpm::GrainField<dim>>> grains;
  for (unsigned int g = 0; g < 2; ++g)
    grains.push_back(
      std::make_unique<gmpm::GrainField<dim>>(grid, nodes, prm.boundary));

  // Random velocities, a function of the particle position only, so the
  // result is the same on any number of ranks.
  const double h = prm.geometry.cell_size()[0];
  for (auto &particle : points.handler())
    {
      Point<dim> x = particle.get_location();
      if (gimp && x[0] > 1 - h)
        {
          // Half-width h / 6 with 3 points per cell: now h / 18 from the side.
          x[0] = 1 - h / 18;
          particle.set_location(x);
        }
      if (gimp)
        particle.set_reference_location(
          grid.mapping().transform_real_to_unit_cell(
            particle.get_surrounding_cell(), x));
      std::mt19937 rng(static_cast<unsigned int>(1e4 * x[0]) * 7919 +
                       static_cast<unsigned int>(1e4 * x[1]));
      std::uniform_real_distribution<double> uniform(-1., 1.);
      double *q = particle.get_properties().data();
      for (unsigned int d = 0; d < dim; ++d)
        q[PP::velocity + d] = uniform(rng);
    }

  gmpm::ParticleGridTransfer<dim> transfer(
    grid, nodes, points, materials, prm.grain_material);
  transfer.locate(grains);
  transfer.particles_to_grid(
    grains, gmpm::ParticleGridTransfer<dim>::ContactFields::normals);

  double         nodal_mass = 0, nodal_volume = 0;
  Tensor<1, dim> nodal_momentum, gradient_sum;
  for (const auto &grain : grains)
    for (unsigned int i = 0; i < grain->mass().locally_owned_size(); ++i)
      {
        nodal_mass += grain->mass().local_element(i) / dim;
        nodal_volume += grain->point_volume().local_element(i) / dim;
        nodal_momentum[i % dim] += grain->momentum().local_element(i);
        gradient_sum[i % dim] += grain->mass_gradient().local_element(i);
      }
  nodal_mass          = Utilities::MPI::sum(nodal_mass, comm);
  nodal_volume        = Utilities::MPI::sum(nodal_volume, comm);
  nodal_momentum      = Utilities::MPI::sum(nodal_momentum, comm);
  gradient_sum        = Utilities::MPI::sum(gradient_sum, comm);
  double point_volume = 0;
  for (const auto &particle : points.handler())
    point_volume += particle.get_properties()[PP::volume];
  point_volume = Utilities::MPI::sum(point_volume, comm);

  const gmpm::EnergyBalance<dim> e = gmpm::compute_energy_balance(
    points, grains, materials, prm.grain_material, comm);
  deallog << shapes << " shape functions:" << std::endl;
  deallog << "points: " << e.n_points << std::endl;
  deallog << "grain DoFs: " << grains[0]->n_dofs() << ' ' << grains[1]->n_dofs()
          << std::endl;
  deallog << "total mass: " << e.mass << std::endl;
  deallog << "nodal mass equals particle mass to 1e-14: "
          << check(std::abs(nodal_mass - e.mass) < 1e-14 * e.mass) << std::endl;
  deallog << "nodal momentum equals particle momentum to 1e-14: "
          << check((nodal_momentum - e.momentum).norm() < 1e-14 * e.mass)
          << std::endl;
  deallog << "nodal point volume equals particle volume to 1e-14: "
          << check(std::abs(nodal_volume - point_volume) < 1e-14 * point_volume)
          << std::endl;
  deallog << "sum of nodal mass gradients (48) vanishes to 1e-12 m_p/dx: "
          << check(gradient_sum.norm() <
                   1e-12 * e.mass / e.n_points / prm.geometry.cell_size()[0])
          << std::endl;
  deallog << "grid kinetic energy <= particle kinetic energy: "
          << check(e.grid_kinetic <= e.particle_kinetic) << std::endl;
  deallog << "K / k = " << e.grid_kinetic / e.particle_kinetic << std::endl;

  nodes.sum_grains(grains);
  double grid_mass = 0;
  for (unsigned int i = 0; i < nodes.mass().locally_owned_size(); ++i)
    grid_mass += nodes.mass().local_element(i) / dim;
  grid_mass = Utilities::MPI::sum(grid_mass, comm);
  deallog << "grid-wide nodal mass equals particle mass to 1e-14: "
          << check(std::abs(grid_mass - e.mass) < 1e-14 * e.mass) << std::endl;
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  test("linear");
  test("uGIMP");
}
