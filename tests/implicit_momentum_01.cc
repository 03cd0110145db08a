// A glancing frictionless collision of two elastic disks of unequal radii
// (r = 0.15 m and 0.1 m, 40 x 40 cells of 0.025 m, far from the walls),
// implicit theta = 1/2 at 5 dt_exp: internal and contact forces sum to zero
// at any iterate, so the total momentum must be conserved to round-off
// whatever the Newton tolerance. Checked at tolerances 1e-3 and 1e-8: the
// largest |P - P0| over the run, relative to |P0|, is below 1e-12; the
// disks do collide (contact nodes in some step, the smaller disk deflected
// by more than 0.1 of its speed).

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr int dim = 2;

  std::string
  scene(const std::string &name, const std::string &tolerance)
  {
    return R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 40, 40
end
)" + elastic_material("disk", "1e6") +
           R"(
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.45
    set Radius = 0.15
    set Material = disk
    set Velocity = 1, 0
  end
  subsection Grain 2
    set Center = 0.62, 0.58
    set Radius = 0.1
    set Material = disk
    set Velocity = -1, 0
  end
end
subsection Time integration
  set Integrator = implicit
  set End time = 0.1
end
subsection Implicit solver
  set Characteristic velocity = 1
  set Tolerance = )" +
           tolerance + R"(
  set Maximum time step factor = 5
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
)" + output_section(name);
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  for (const std::string tolerance : {"1e-3", "1e-8"})
    {
      const std::string name = "implicit_momentum_01_" + tolerance;
      write_file(name + ".prm", scene(name, tolerance));
      gmpm::parameters::RunParameters<dim> prm;
      prm.read(name + ".prm");
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const Tensor<1, dim> P0 = simulator.energy_balance().momentum;
      const double         scale =
        std::abs(gmpm::measure_grain_motion(simulator.material_points(), 2)[0]
                   .momentum[0]);
      double max_drift = 0;
      while (simulator.advance())
        max_drift = std::max(max_drift,
                             (simulator.energy_balance().momentum - P0).norm());
      const auto motion =
        gmpm::measure_grain_motion(simulator.material_points(), 2);
      const StatisticsTable statistics(name + "/statistics.csv");
      unsigned int          contact_steps = 0;
      for (unsigned int i = 1; i < statistics.size(); ++i)
        contact_steps += statistics.at(i, "contact_nodes") > 0;
      deallog << "tolerance " << tolerance << ":" << std::endl;
      deallog << "  rows read: " << check(statistics.size() > 50) << std::endl;
      deallog << "  the disks touched: " << check(contact_steps > 0)
              << std::endl;
      deallog << "  small disk deflected (|v_y| > 0.1 m/s): "
              << check(std::abs(motion[1].velocity()[1]) > 0.1) << std::endl;
      deallog << "  max |P - P0| / |P_1(0)| < 1e-12: "
              << check(max_drift < 1e-12 * scale) << std::endl;
    }
}
