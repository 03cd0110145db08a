// Bonds, Eq. (12). Two elastic boxes side by side share the nodes of their
// common face at the start and are bonded.
//
// Shear: the left box slides along the face at v while the right one is at
// rest. Bonded, they move as one rigid body: the pair turns at the angular
// velocity omega = L / I of its initial points, and the offset of the two
// centroids turns with it (to 10 %, the rest being elastic shear over the
// run of 17 shear-wave transits of a box); without a bond (frictionless)
// the left box slides by the full v t.
//
// Pull: the boxes move apart at -v and +v. The face is held at rest, so the
// tension there rises to the plane-wave value sigma* = rho c_P v until the
// wave comes back from the free ends as compression. Over three transits
// of a box a bond of 1.5 sigma* holds and the centroids stay within
// v t / 2 of their start distance; bonds of 0.25, 0.5 and 0.75 sigma*
// break, later for the stronger bond (the traction has to rise further),
// and the boxes then separate by more than v t.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include <cmath>
#include <sstream>

#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr double v = 0.01;

  struct Outcome
  {
    double gap_change;   // change of the centroid distance along x (m)
    double slip;         // change of the centroid offset along y (m)
    double rigid_slip;   // that change for a rigid rotation at omega = L/I
    double debond_time;  // time of the first row with a broken bond, or -1
    double bonded_pairs; // at the end
    double momentum;     // max |total momentum| / (m v) over the run
  };

  Outcome
  run(const double sigma_bond, const bool shear)
  {
    const double       end_time = shear ? 0.5 : 0.05;
    std::ostringstream text;
    text << R"(
subsection Geometry
  set Number of cells = 40, 40
end
subsection Materials
  subsection Material 1
    set Elastic constants = Young and Poisson
    set Young's modulus = 1e5
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.3, 0.4
    set Upper corner = 0.5, 0.6
    set Velocity = )"
         << (shear ? "0, " : "-") << v << (shear ? "" : ", 0") << R"(
  end
  subsection Grain 2
    set Shape = box
    set Lower corner = 0.5, 0.4
    set Upper corner = 0.7, 0.6
    set Velocity = )"
         << (shear ? 0. : v) << R"(, 0
  end
end
subsection Time integration
  set End time = )"
         << end_time << R"(
  set Time step control = fixed
  set Time step = 2e-4
end
subsection Contact
  set Bond strength = )"
         << sigma_bond << R"(
end
subsection Output
  set Directory = bond_01_output
  set Progress interval = 0
end
)";
    write_file("bond_01.prm", text.str());
    gmpm::parameters::RunParameters<2> prm;
    prm.read("bond_01.prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.initialize();
    const auto s0 = gmpm::measure_grain_motion(simulator.material_points(), 2);

    // Angular momentum and moment of inertia about the centre of mass.
    const Tensor<1, 2> x_cm =
      (s0[0].mass * s0[0].centre_of_mass + s0[1].mass * s0[1].centre_of_mass) /
      (s0[0].mass + s0[1].mass);
    std::vector<double> local(2, 0.), sums(2);
    for (const auto &p : simulator.material_points().handler())
      {
        using PP             = gmpm::PointProperties<2>;
        const double      *q = p.get_properties().data();
        const Tensor<1, 2> r = p.get_location() - Point<2>(x_cm);
        local[0] +=
          q[PP::mass] * (r[0] * q[PP::velocity + 1] - r[1] * q[PP::velocity]);
        local[1] += q[PP::mass] * r.norm_square();
      }
    Utilities::MPI::sum(local, MPI_COMM_WORLD, sums);
    const double       angle  = sums[0] / sums[1] * end_time;
    const Tensor<1, 2> offset = s0[0].centre_of_mass - s0[1].centre_of_mass;

    double max_momentum = 0;
    do
      max_momentum =
        std::max(max_momentum,
                 simulator.energy_balance().momentum.norm() / (s0[0].mass * v));
    while (simulator.advance());
    const auto s1 = gmpm::measure_grain_motion(simulator.material_points(), 2);

    Outcome outcome;
    outcome.gap_change = (s1[1].centre_of_mass[0] - s1[0].centre_of_mass[0]) -
                         (s0[1].centre_of_mass[0] - s0[0].centre_of_mass[0]);
    outcome.slip = (s1[0].centre_of_mass[1] - s1[1].centre_of_mass[1]) -
                   (s0[0].centre_of_mass[1] - s0[1].centre_of_mass[1]);
    outcome.rigid_slip =
      std::sin(angle) * offset[0] + (std::cos(angle) - 1) * offset[1];
    outcome.momentum    = max_momentum;
    outcome.debond_time = -1;
    const StatisticsTable statistics("bond_01_output/statistics.csv");
    for (unsigned int r = 0; r < statistics.size(); ++r)
      if (statistics.at(r, "debonded_pairs") > 0 && outcome.debond_time < 0)
        outcome.debond_time = statistics.at(r, "time");
    outcome.bonded_pairs = statistics.back("bonded_pairs");
    return outcome;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit   log(argc, argv);
  const double T = 0.05;

  // sigma* = rho c_P v with rho = 1000, K = E / (3 (1 - 2 nu)) and
  // mu = E / (2 (1 + nu)).
  const double E = 1e5, nu = 0.3, rho = 1000;
  const double K = E / (3 * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double sigma_star = rho * std::sqrt((K + 4. / 3. * mu) / rho) * v;

  const Outcome stuck = run(1e6, true), free = run(0, true);
  deallog << "shear, bonded: rigid turn, |slip / rigid slip - 1| < 0.1: "
          << check(std::abs(stuck.slip / stuck.rigid_slip - 1) < 0.1)
          << std::endl;
  deallog << "shear, no bond: slip > 0.99 v t: "
          << check(free.slip > 0.99 * v * 0.5) << std::endl;
  deallog << "shear, bonded: |total momentum - m v| < 1e-12 m v: "
          << check(std::abs(stuck.momentum - 1) < 1e-12) << std::endl;
  deallog << "shear, bonded: one bonded pair at the end: "
          << check(stuck.bonded_pairs == 1 && stuck.debond_time < 0)
          << std::endl;

  const Outcome holds = run(1.5 * sigma_star, false);
  deallog << "pull, sigma_bond = 1.5 sigma*: never debonds: "
          << check(holds.debond_time < 0 && holds.bonded_pairs == 1)
          << std::endl;
  deallog << "pull, sigma_bond = 1.5 sigma*: |gap change| < v t / 2: "
          << check(std::abs(holds.gap_change) < 0.5 * v * T) << std::endl;

  double previous = 0;
  for (const double fraction : {0.25, 0.5, 0.75})
    {
      const Outcome breaks = run(fraction * sigma_star, false);
      deallog << "pull, sigma_bond = " << fraction
              << " sigma*: debonds, after the previous weaker bond: "
              << check(breaks.debond_time > previous &&
                       breaks.bonded_pairs == 0)
              << std::endl;
      previous = breaks.debond_time;
      deallog << "pull, sigma_bond = " << fraction
              << " sigma*: the boxes separate (gap grows > v t): "
              << check(breaks.gap_change > v * T) << std::endl;
    }
}
