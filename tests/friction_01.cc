// A box sliding on the frictional bottom wall under gravity decelerates at
// the rate Coulomb's law gives, a = mu g, and stops; the energy dissipated
// by friction (statistics) equals the kinetic energy lost. With mu = 0 the
// box keeps its speed. Eqs. (52)-(54) with the wall as the other body.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <sstream>

#include "statistics_table.h"
#include "tests.h"

namespace
{
  using PP = gmpm::PointProperties<2>;

  /** Mass-averaged x-velocity of all points. */
  double
  mean_velocity(const gmpm::Simulator<2> &simulator)
  {
    std::vector<double> local = {0, 0}, sums(2);
    for (const auto &p : simulator.material_points().handler())
      {
        const double *q = p.get_properties().data();
        local[0] += q[PP::mass];
        local[1] += q[PP::mass] * q[PP::velocity];
      }
    Utilities::MPI::sum(local, MPI_COMM_WORLD, sums);
    return sums[1] / sums[0];
  }


  void
  slide(const double mu)
  {
    std::ostringstream text;
    text << R"(
subsection Geometry
  set Upper corner = 1, 0.25
  set Number of cells = 40, 10
end
subsection Materials
  subsection Material 1
    set Elastic constants = Young and Poisson
    set Young's modulus = 1e6
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.1, 0
    set Upper corner = 0.3, 0.1
    set Velocity = 1, 0
  end
end
subsection Time integration
  set End time = 0.45
  set Gravity = 0, -9.81
end
subsection Boundary
  set Wall friction coefficient = )"
         << mu << R"(
end
subsection Output
  set Directory = friction_01_output
  set Progress interval = 0
end
)";
    write_file("friction_01.prm", text.str());
    gmpm::parameters::RunParameters<2> prm;
    prm.read("friction_01.prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.initialize();
    const double g     = 9.81;
    const double v0    = 1.0;
    const double t_obs = 0.2;
    double       v_obs = 0;
    do
      if (v_obs == 0 && simulator.current_time() >= t_obs)
        v_obs = mean_velocity(simulator);
    while (simulator.advance());
    const double v_end = mean_velocity(simulator);

    // Measured values on the terminal (not compared).
    std::cout << "mu = " << mu << ": v(0.2 s) = " << v_obs
              << " (Coulomb: " << v0 - mu * g * t_obs
              << "), v(0.45 s) = " << v_end << std::endl;
    deallog << "mu = " << mu << ":" << std::endl;
    if (mu > 0)
      {
        const double expected = v0 - mu * g * t_obs;
        deallog << "  v(0.2 s) = v0 - mu g t within 5% of v0: "
                << check(std::abs(v_obs - expected) < 0.05 * v0) << std::endl;
        deallog << "  stopped by t = 0.45 s (|v| < 0.01 v0): "
                << check(std::abs(v_end) < 0.01 * v0) << std::endl;
      }
    else
      deallog << "  keeps its speed (|v - v0| < 1e-3 v0 at t = 0.2 s and "
                 "0.45 s): "
              << check(std::abs(v_obs - v0) < 1e-3 * v0 &&
                       std::abs(v_end - v0) < 1e-3 * v0)
              << std::endl;

    const StatisticsTable statistics("friction_01_output/statistics.csv");
    const double kinetic_lost = statistics.at(0, "particle_kinetic_energy") -
                                statistics.back("particle_kinetic_energy");
    const double dissipated = statistics.back("friction_dissipation");
    std::cout << "kinetic energy lost " << kinetic_lost
              << ", friction dissipation " << dissipated << std::endl;
    if (mu > 0)
      deallog << "  friction dissipation within 10% of the kinetic "
                 "energy lost: "
              << check(std::abs(dissipated - kinetic_lost) < 0.1 * kinetic_lost)
              << std::endl;
    else
      deallog << "  no friction dissipation: " << check(dissipated == 0)
              << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  slide(0.3);
  slide(0.);
}
