// A solid elastic disk (R = 0.2 m, E = 1 MPa, nu = 0.3, rho = 1000 kg/m^3)
// released at rest on the floor of an incline (gravity tilted). Without
// friction it must slide at a = g sin(alpha) without turning (tan(alpha) =
// 0.2, 8 cells across the radius): checked to 1 %, explicit (alpha = 0.25)
// and implicit (theta = 1/2, 10 dt_exp). With wall friction mu = 0.8 above
// tan(alpha) / 3 (tan(alpha) = 0.5) it should roll without slip at
// a = (2/3) g sin(alpha), omega = -v / R. With the paper's wall contact
// ('Wall contact detection = shared node') it does not: the grid contact
// makes a floor of the nodes the disk's bottom cell row reaches, so the
// disk rolls with a resistance that falls slowly with the cell size and
// rides up to about a cell above the floor (measured a / a_exact 0.56 at
// 8 cells, 0.77 at 16). With 'gap' the wall corrects only nodes whose
// material lies within half a cell of the floor: a / a_exact 0.84
// (explicit) and 0.83 (implicit) at 8 cells, 0.91 at 16, rolling ratio
// 0.95-1.03, rise a quarter to a third of a cell. The test prints the
// mean acceleration 2 dx / t^2 over 0.4 s, the rolling ratio -omega R / v
// at the end and the largest rise of the centre (in cells), and bounds
// them near the measured values so that a change is seen. (At tan(alpha)
// = 0.2 the 8-cell disk, whose lowest row of points is a flat of 3.5
// cells, does not tip at all with shared nodes: a / a_exact = 0.09.)
// With uGIMP shape functions (Geometry/Shape functions) the disk slides
// exactly too and rolls as with linear ones (gap, 8 cells: a / a_exact
// 0.84, rolling ratio 1.00): the rolling resistance is the wall contact's,
// not the cell crossings'.
#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "tests.h"

namespace
{
  constexpr int    dim = 2;
  constexpr double g = 9.81, R = 0.2;

  std::string
  scene(const std::string &name,
        const std::string &integrator,
        const double       tan_alpha,
        const double       mu,
        const unsigned int cells_per_radius,
        const std::string &detection,
        const std::string &shapes)
  {
    const double alpha = std::atan(tan_alpha);
    return R"(
subsection Geometry
  set Upper corner = 1.5, 0.5
  set Number of cells = )" +
           std::to_string(15 * cells_per_radius / 2) + ", " +
           std::to_string(5 * cells_per_radius / 2) + R"(
  set Shape functions = )" +
           shapes + R"(
end
)" + elastic_material("disk", "1e6") +
           R"(
subsection Grains
  subsection Grain 1
    set Center = 0.3, 0.2
    set Radius = 0.2
    set Material = disk
  end
end
subsection Time integration
  set Integrator = )" +
           integrator + R"(
  set End time = 0.4
  set Gravity = )" +
           std::to_string(g * std::sin(alpha)) + ", " +
           std::to_string(-g * std::cos(alpha)) + R"(
end
subsection Implicit solver
  set Characteristic velocity = 0.1
  set Maximum time step factor = 10
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
subsection Boundary
  set Wall friction coefficient = )" +
           std::to_string(mu) + R"(
  set Wall contact detection = )" +
           detection + R"(
end
)" + output_section(name);
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  struct Case
  {
    std::string  integrator;
    double       tan_alpha, mu;
    unsigned int cells;
    std::string  detection;
    double       min_a, min_rolling, max_rise;
    std::string  shapes = "linear";
  };
  for (const Case &c :
       {Case{"explicit", 0.2, 0, 8, "shared node", 0.99, 0, 0.1},
        Case{"implicit", 0.2, 0, 8, "shared node", 0.99, 0, 0.1},
        Case{"explicit", 0.5, 0.8, 8, "shared node", 0.5, 0.6, 1},
        Case{"implicit", 0.5, 0.8, 8, "shared node", 0.5, 0.75, 1},
        Case{"implicit", 0.5, 0.8, 16, "shared node", 0.7, 0.85, 1},
        Case{"explicit", 0.2, 0, 8, "gap", 0.99, 0, 0.1},
        Case{"explicit", 0.5, 0.8, 8, "gap", 0.8, 0.95, 0.3},
        Case{"implicit", 0.5, 0.8, 8, "gap", 0.8, 0.95, 0.3},
        Case{"implicit", 0.5, 0.8, 16, "gap", 0.89, 0.92, 0.4},
        Case{"explicit", 0.2, 0, 8, "shared node", 0.99, 0, 0.1, "uGIMP"},
        Case{"implicit", 0.5, 0.8, 8, "gap", 0.8, 0.95, 0.3, "uGIMP"}})
    {
      const std::string name = "rolling_disk_01_" + c.integrator + "_" +
                               (c.mu > 0 ? "friction_" : "frictionless_") +
                               std::to_string(c.cells) +
                               (c.detection == "gap" ? "_gap" : "") +
                               (c.shapes == "uGIMP" ? "_ugimp" : "");
      write_file(name + ".prm",
                 scene(name,
                       c.integrator,
                       c.tan_alpha,
                       c.mu,
                       c.cells,
                       c.detection,
                       c.shapes));
      gmpm::parameters::RunParameters<dim> prm;
      prm.read(name + ".prm");
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const auto start =
        gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
      double max_rise = 0;
      while (simulator.advance())
        max_rise =
          std::max(max_rise,
                   gmpm::measure_grain_motion(simulator.material_points(), 1)[0]
                       .centre_of_mass[1] -
                     start.centre_of_mass[1]);
      const auto end =
        gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
      const double t = simulator.current_time();
      const double h = prm.geometry.cell_size()[0];
      const double a =
        2 * (end.centre_of_mass[0] - start.centre_of_mass[0]) / (t * t);
      const double sin_alpha = std::sin(std::atan(c.tan_alpha));
      const double a_exact   = (c.mu > 0 ? 2. / 3 : 1.) * g * sin_alpha;
      const double rolling = -end.angular_momentum[0] / end.moment_of_inertia *
                             R / end.velocity()[0];
      deallog << name << ":" << std::endl;
      if (c.mu == 0)
        {
          deallog << "  a / (g sin(alpha)) within 1 % of 1: "
                  << check(std::abs(a / a_exact - 1) < 0.01) << std::endl;
          deallog << "  |omega R / v| below 0.01: "
                  << check(std::abs(rolling) < 0.01) << std::endl;
        }
      else
        {
          deallog << "  a / (2/3 g sin(alpha)) = " << a / a_exact << ", above "
                  << c.min_a << ": " << check(a / a_exact > c.min_a)
                  << std::endl;
          deallog << "  -omega R / v = " << rolling << ", above "
                  << c.min_rolling << ": " << check(rolling > c.min_rolling)
                  << std::endl;
        }
      deallog << "  largest rise / dx = " << max_rise / h << ", below "
              << c.max_rise << ": " << check(max_rise < c.max_rise * h)
              << std::endl;
    }
}
