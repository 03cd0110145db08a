// Grains/Grain N/Velocity function: an initial velocity field per grain.
// A free disk (R = 0.2 m, 16 cells of 0.0125 m across the radius,
// E = 1 MPa) started in rigid rotation v = omega (-(y - y_c), x - x_c) at
// omega = 2 rad/s about its centre, far from the walls: at t = 0 its
// grain statistics give L / I = omega to round-off (the points carry the
// field exactly) and zero momentum; over 0.1 s (a fifth of a turn) the
// momentum stays zero to round-off, the centre of mass stays put and
// L / I stays within 1 % of omega (the explicit transfer loses a little
// rotation to the lumped mass; the loss is printed). A second grain with a
// linear field v = (0.1 x, 0) has the mean velocity 0.1 x_c. The particle
// output (ParticleFrame) holds one data row per field name, and its
// velocity and mass rows are the points' values. Bad fields are refused
// naming the entry.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/io/particle_frame.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <algorithm>

#include "scenes.h"
#include "tests.h"

namespace
{
  constexpr int dim = 2;

  std::string
  scene(const std::string &name, const std::string &field)
  {
    return R"(
subsection Geometry
  set Upper corner = 1.5, 1
  set Number of cells = 120, 80
end
)" + elastic_material("disk", "1e6") +
           R"(
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.5, 0.5
    set Radius = 0.2
    set Material = disk
    set Velocity function = )" +
           field + R"(
  end
  subsection Grain 2
    set Shape = box
    set Lower corner = 1.0, 0.4
    set Upper corner = 1.2, 0.6
    set Material = disk
    set Velocity function = 0.1*x; 0
  end
end
subsection Time integration
  set End time = 0.1
end
)" + output_section(name);
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit   log(argc, argv);
  const double omega = 2;
  write_file("velocity_function_01.prm",
             scene("velocity_function_01", "-2*(y - 0.5); 2*(x - 0.5)"));
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("velocity_function_01.prm");
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  const auto start = gmpm::measure_grain_motion(simulator.material_points(), 2);
  const double L0  = start[0].angular_momentum[0];
  const double I0  = start[0].moment_of_inertia;
  deallog << "L / I at t = 0 equals omega to 1e-12: "
          << check(std::abs(L0 / I0 - omega) < 1e-12 * omega) << std::endl;
  const double p_scale = start[0].mass * omega * 0.2;
  deallog << "momentum of the disk at t = 0 zero to 1e-12: "
          << check(start[0].momentum.norm() < 1e-12 * p_scale) << std::endl;
  deallog << "box mean velocity / (0.1 x_c) = "
          << start[1].velocity()[0] / (0.1 * start[1].centre_of_mass[0])
          << std::endl;
  {
    using PP             = gmpm::PointProperties<dim>;
    const auto materials = gmpm::create_material_models<dim>(prm.materials);
    const gmpm::ParticleFrame<dim> frame(simulator.material_points(),
                                         materials,
                                         prm.grain_material,
                                         1.);
    const std::vector<std::string> names = frame.get_dataset_names();
    const unsigned int             mass_row =
      std::find(names.begin(), names.end(), "mass") - names.begin();
    const unsigned int velocity_row =
      std::find(names.begin(), names.end(), "velocity") - names.begin();
    bool rows_match =
      mass_row < names.size() && velocity_row + 1 < names.size();
    unsigned int k = 0;
    for (const auto &p : simulator.material_points().handler())
      {
        const auto   &patch = frame.get_patches()[k++];
        const double *q     = p.get_properties().data();
        // The patch data are floats.
        const auto same = [](const float a, const double b) {
          return std::abs(a - b) <= 1e-6 * std::abs(b);
        };
        rows_match = rows_match && patch.data.n_rows() == names.size() &&
                     same(patch.data(mass_row, 0), q[PP::mass]) &&
                     same(patch.data(velocity_row, 0), q[PP::velocity]) &&
                     same(patch.data(velocity_row + 1, 0), q[PP::velocity + 1]);
      }
    deallog << "particle output: one row per name, mass and velocity rows "
               "are the points' values: "
            << check(k > 0 && rows_match) << std::endl;
  }
  double max_momentum = 0, max_shift = 0;
  while (simulator.advance())
    {
      const auto m =
        gmpm::measure_grain_motion(simulator.material_points(), 2)[0];
      max_momentum = std::max(max_momentum, m.momentum.norm());
      max_shift =
        std::max(max_shift, m.centre_of_mass.distance(start[0].centre_of_mass));
    }
  const auto end =
    gmpm::measure_grain_motion(simulator.material_points(), 2)[0];
  const double ratio = end.angular_momentum[0] / end.moment_of_inertia / omega;
  deallog << "disk momentum stays zero to 1e-12: "
          << check(max_momentum < 1e-12 * p_scale) << std::endl;
  deallog << "centre of mass moves by less than 1e-9 m: "
          << check(max_shift < 1e-9) << std::endl;
  deallog << "L / I / omega at t = 0.1 s = " << ratio
          << ", within 1 %: " << check(std::abs(ratio - 1) < 0.01) << std::endl;

  for (const std::string bad : {"1; 2; 3", "sqrt(-1-x*x); 0", "q; 0"})
    {
      write_file("velocity_function_01_bad.prm",
                 scene("velocity_function_01_bad", bad));
      gmpm::parameters::RunParameters<dim> bad_prm;
      try
        {
          bad_prm.read("velocity_function_01_bad.prm");
          deallog << "'" << bad << "' accepted: NO" << std::endl;
        }
      catch (const std::exception &e)
        {
          const std::string what = e.what();
          deallog << "'" << bad << "' refused naming the entry: "
                  << check(what.find("Grains/Grain 1/Velocity function") !=
                           std::string::npos)
                  << std::endl;
        }
    }
}
