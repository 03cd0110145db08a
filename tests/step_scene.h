#ifndef gmpm_tests_step_scene_h
#define gmpm_tests_step_scene_h

// The wiring of the simulator's modules for tests that drive them
// directly: grid, nodes, materials, seeded points, one field per grain,
// transfer, driven grains, grain contact (with more than one grain), walls
// and the step context, with the points located and transferred to the
// grid.

#include <gmpm/contact/grain_contact.h>
#include <gmpm/contact/prescribed_motion.h>
#include <gmpm/contact/walls.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/integrators/step_context.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/particle_grid_transfer.h>

#include <deal.II/base/timer.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

template <int dim>
struct StepScene
{
  using ContactFields = typename gmpm::ParticleGridTransfer<dim>::ContactFields;

  /** The scene of the parameter file @p prm_file, transferred to the grid
   *  with @p fields. */
  StepScene(const std::string &prm_file, const ContactFields fields)
    : prm(read(prm_file))
    , grid(prm.geometry, MPI_COMM_WORLD, prm.boundary.periodic_directions())
    , grid_nodes(grid)
    , materials(gmpm::create_material_models<dim>(prm.materials))
    , points(grid, gmpm::n_state_variables(materials, prm.grain_material))
    , transfer(grid,
               grid_nodes,
               points,
               materials,
               prm.grain_material,
               prm.boundary.wall_sides())
    , prescribed(prm.grains)
    , contact(prm.grains.grains.size() > 1 ?
                std::make_unique<gmpm::GrainContact<dim>>(
                  grid_nodes,
                  prm.contact,
                  prm.grain_material,
                  prescribed,
                  grid.min_cell_size() /
                    gmpm::max_wave_speed(materials, prm.grain_material)) :
                nullptr)
    , walls(prm.boundary)
    , timer(std::cout,
            dealii::TimerOutput::never,
            dealii::TimerOutput::wall_times)
    , context{transfer,
              contact.get(),
              walls,
              prescribed,
              gmpm::BodyForce<dim>(prm.time),
              grid,
              timer}
  {
    points.seed(prm.grains, prm.materials, prm.grain_material);
    for (unsigned int g = 0; g < prm.grains.grains.size(); ++g)
      grains.push_back(std::make_unique<gmpm::GrainField<dim>>(
        grid, grid_nodes, prm.boundary, prm.contact.bonding()));
    transfer.locate(grains);
    transfer.particles_to_grid(grains, fields);
  }

  /** The largest wave speed of the grains' materials (m/s). */
  double
  max_wave_speed() const
  {
    return gmpm::max_wave_speed(materials, prm.grain_material);
  }

  static gmpm::parameters::RunParameters<dim>
  read(const std::string &prm_file)
  {
    gmpm::parameters::RunParameters<dim> parameters;
    parameters.read(prm_file);
    return parameters;
  }

  const gmpm::parameters::RunParameters<dim>             prm;
  gmpm::BackgroundGrid<dim>                              grid;
  gmpm::GridNodes<dim>                                   grid_nodes;
  std::vector<std::unique_ptr<gmpm::MaterialModel<dim>>> materials;
  gmpm::MaterialPoints<dim>                              points;
  std::vector<std::unique_ptr<gmpm::GrainField<dim>>>    grains;
  gmpm::ParticleGridTransfer<dim>                        transfer;
  gmpm::PrescribedMotion<dim>                            prescribed;
  std::unique_ptr<gmpm::GrainContact<dim>>               contact;
  gmpm::Walls<dim>                                       walls;
  dealii::TimerOutput                                    timer;
  gmpm::StepContext<dim>                                 context;
};

/**
 * The scene of the theta-residual tests: two elastic disks (R = 0.2 m,
 * soft) that approach each other at 1 m/s each across one cell of a
 * 16 x 16 grid, under gravity, with friction 0.3.
 */
inline std::string
two_disks_prm()
{
  return R"(subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 16, 16
end
subsection Materials
  subsection Material 1
    set Name = soft
    set Density = 1000
    set Bulk modulus = 1e6
    set Shear modulus = 5e5
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.29, 0.5
    set Radius = 0.2
    set Material = soft
    set Velocity = 1, 0
  end
  subsection Grain 2
    set Center = 0.71, 0.5
    set Radius = 0.2
    set Material = soft
    set Velocity = -1, 0
  end
end
subsection Time integration
  set Gravity = 0, -10
end
subsection Contact
  set Friction coefficient = 0.3
end
)";
}

#endif
