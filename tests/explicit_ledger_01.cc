// The energy ledger of the explicit scheme closes (issue: the ledger did
// not close in explicit runs). Per step, k^1 - k^0 = Delta K - L exactly
// (L the lumped-mass decrement (84)); the grid kinetic energy change
// Delta K less the work of the corrections (79), the strain energy change,
// the plastic and damping losses and the work of gravity is the energy the
// staggered update adds, booked as -leapfrog_dissipation. So energy_balance
// is zero to round-off in every explicit scene.
//
// Analytic case, free fall of an elastic box from rest (fixed dt, n steps,
// T = n dt, no contact): the grid velocity is exact, v^n = g T, so
// E = M g^2 T^2 / 2 and the box stays unstrained; the points move with
// v^1, so the work of gravity is G = M g^2 dt^2 (1 + ... + n)
// = M g^2 T (T + dt) / 2, and the scheme loses against the potential
// energy leapfrog_dissipation = G - E = M g^2 T dt / 2.
//
// Closure, |energy_balance| < 1e-12 in every row, in scenes with each term:
// a glancing frictional collision of two disks with volume weighting, a
// box sliding down a frictional incline (wall, friction, gravity), a
// piston driven into a box on the floor (driven grain work) and a damped
// box settling on the floor. The ledger terms are printed relative to
// the largest total energy.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr int dim = 2;

  StatisticsTable
  run(const std::string &name, const std::string &text)
  {
    write_file(name + ".prm", text + output_section(name));
    gmpm::parameters::RunParameters<dim> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
    simulator.run();
    return StatisticsTable(name + "/statistics.csv");
  }


  double
  max_abs(const std::vector<double> &values)
  {
    double m = 0;
    for (const double v : values)
      m = std::max(m, std::abs(v));
    return m;
  }


  void
  free_fall()
  {
    const double          g = 9.81, dt = 1e-3, T = 0.1;
    const std::string     name = "explicit_ledger_01_free_fall";
    const StatisticsTable s = run(name, elastic_material("grain", "1e6") + R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 20, 20
end
subsection Grains
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.4, 0.6
    set Upper corner = 0.6, 0.8
  end
end
subsection Time integration
  set End time = 0.1
  set Time step control = fixed
  set Time step = 1e-3
  set Gravity = 0, -9.81
end
)");
    // The box covers whole cells, so its points carry rho times its area.
    const double M = 1000 * 0.2 * 0.2;
    const double E = s.back("total_energy");
    deallog << "free fall:" << std::endl;
    deallog << "  steps = " << s.back("step") << std::endl;
    deallog << "  E / (M g^2 T^2 / 2) = 1 to 1e-9: "
            << check(std::abs(E / (0.5 * M * g * g * T * T) - 1) < 1e-9)
            << std::endl;
    deallog << "  strain energy / E below 1e-12: "
            << check(s.back("strain_energy") < 1e-12 * E) << std::endl;
    deallog << "  gravity_work / (M g^2 T (T + dt) / 2) = 1 to 1e-9: "
            << check(std::abs(s.back("gravity_work") /
                                (0.5 * M * g * g * T * (T + dt)) -
                              1) < 1e-9)
            << std::endl;
    deallog << "  leapfrog_dissipation / (M g^2 T dt / 2) = 1 to 1e-9: "
            << check(std::abs(s.back("leapfrog_dissipation") /
                                (0.5 * M * g * g * T * dt) -
                              1) < 1e-9)
            << std::endl;
    deallog << "  |energy_balance| below 1e-12 in every row: "
            << check(max_abs(s.column("energy_balance")) < 1e-12) << std::endl;
  }


  /**
   * An elastic box (E = 1 MPa) on a floor wall with friction coefficient
   * @p friction, to @p end_time, with the extra Time integration entries
   * @p time_integration.
   */
  std::string
  box_on_floor(const std::string &end_time,
               const std::string &time_integration,
               const std::string &friction)
  {
    return elastic_material("grain", "1e6") + R"(
subsection Geometry
  set Upper corner = 1, 0.5
  set Number of cells = 40, 20
end
subsection Grains
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.25, 0
    set Upper corner = 0.5, 0.25
  end
end
subsection Time integration
  set End time = )" +
           end_time + "\n" + time_integration + R"(end
subsection Boundary
  set Bottom = wall
  set Wall friction coefficient = )" +
           friction + R"(
end
)";
  }


  void
  closure(const std::string &scene, const std::string &text)
  {
    const StatisticsTable s = run("explicit_ledger_01_" + scene, text);
    const double          E = max_abs(s.column("total_energy"));
    deallog << scene << ":" << std::endl;
    deallog << "  rows = " << s.size() << std::endl;
    for (const std::string column : {"lumped_mass_dissipation",
                                     "leapfrog_dissipation",
                                     "friction_dissipation",
                                     "damping_dissipation",
                                     "normal_contact_work",
                                     "gravity_work",
                                     "driven_grain_work"})
      deallog << "  " << column << " / max E = " << s.back(column) / E
              << std::endl;
    deallog << "  |energy_balance| below 1e-12 in every row: "
            << check(max_abs(s.column("energy_balance")) < 1e-12) << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  free_fall();

  closure("collision", elastic_material("grain", "1e4") + R"(
subsection Geometry
  set Upper corner = 1, 0.5
  set Number of cells = 40, 20
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.2
    set Radius = 0.12
    set Velocity = 0.5, 0
  end
  subsection Grain 2
    set Center = 0.7, 0.3
    set Radius = 0.08
    set Velocity = -0.5, 0
  end
end
subsection Time integration
  set End time = 0.6
end
subsection Contact
  set Volume weighting = true
  set Friction coefficient = 0.3
end
)");

  closure("incline", box_on_floor("0.1", "  set Gravity = 4.9, -8.5\n", "0.3"));

  closure("piston", piston_on_box_scene("0.02") + R"(
subsection Time integration
  set End time = 0.05
end
)");

  closure("damped",
          box_on_floor("0.05",
                       "  set Gravity = 0, -9.81\n"
                       "  set Damping = viscous\n"
                       "  set Damping coefficient = 100\n",
                       "0"));
}
