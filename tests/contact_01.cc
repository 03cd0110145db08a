// Two identical elastic disks in a head-on collision, frictionless contact
// (Section 3.4): total momentum is zero to round-off at every step, no point
// of one disk comes closer than R - dx/2 to the other disk's centroid, the
// disks separate and move apart afterwards. Without volume weighting the
// normal correction does no work, Eq. (79), to round-off; with it the
// correction only dissipates (work <= 0 when V_f <= 1).
//@ label debug

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include <sstream>

#include "statistics_table.h"
#include "tests.h"

namespace
{
  using PP = gmpm::PointProperties<2>;


  void
  collide(const bool volume_weighting)
  {
    write_file("contact_01.prm",
               std::string(R"(
subsection Geometry
  set Upper corner = 1, 0.5
  set Number of cells = 64, 32
end
subsection Materials
  subsection Material 1
    set Elastic constants = Young and Poisson
    set Young's modulus = 1e3
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.25
    set Radius = 0.15
    set Velocity = 0.03, 0
  end
  subsection Grain 2
    set Center = 0.7, 0.25
    set Radius = 0.15
    set Velocity = -0.03, 0
  end
end
subsection Time integration
  set End time = 3
  set Time step control = fixed
  set Time step = 2e-3
end
subsection Contact
  set Volume weighting = )") +
                 (volume_weighting ? "true" : "false") + R"(
end
subsection Output
  set Directory = contact_01_output
  set Progress interval = 0
end
)");
    gmpm::parameters::RunParameters<2> prm;
    prm.read("contact_01.prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.initialize();
    const double R = 0.15;
    const double h = prm.geometry.cell_size()[0];
    const auto s0  = gmpm::measure_grain_motion(simulator.material_points(), 2);
    const double E0 = simulator.energy_balance().total();

    double max_momentum = 0, min_distance = 1e300;
    bool   touched = false;
    do
      {
        const auto s =
          gmpm::measure_grain_motion(simulator.material_points(), 2);
        max_momentum =
          std::max(max_momentum, (s[0].momentum + s[1].momentum).norm());
        double local_min = 1e300;
        for (const auto &p : simulator.material_points().handler())
          {
            const unsigned int g = p.get_properties()[PP::grain];
            local_min =
              std::min(local_min,
                       (p.get_location() - s[1 - g].centre_of_mass).norm());
          }
        min_distance = std::min(min_distance,
                                Utilities::MPI::min(local_min, MPI_COMM_WORLD));
        touched      = touched || s[0].momentum[0] < 0.99 * s0[0].momentum[0];
    } while (simulator.advance());
    const auto s1 = gmpm::measure_grain_motion(simulator.material_points(), 2);

    // The last statistics row holds the accumulated normal contact work.
    const StatisticsTable statistics("contact_01_output/statistics.csv");
    const double          contact_nodes = statistics.back("contact_nodes");
    const double          normal_work = statistics.back("normal_contact_work");

    deallog << "volume weighting " << (volume_weighting ? "on" : "off") << ":"
            << std::endl;
    deallog << "  |total momentum| < 1e-12 |p_A| every step: "
            << check(max_momentum < 1e-12 * s0[0].momentum.norm()) << std::endl;
    deallog << "  the disks collided: " << check(touched) << std::endl;
    deallog << "  no point closer than R - dx/2 to the other centroid: "
            << check(min_distance > R - 0.5 * h) << std::endl;
    deallog << "  moving apart at the end: "
            << check(s1[0].momentum[0] < 0 && s1[1].momentum[0] > 0 &&
                     (s1[1].centre_of_mass - s1[0].centre_of_mass).norm() >
                       2 * R)
            << std::endl;
    deallog << "  no contact nodes at the end: " << check(contact_nodes == 0)
            << std::endl;
    if (volume_weighting)
      deallog << "  normal contact work <= 0: " << check(normal_work <= 0)
              << std::endl;
    else
      deallog << "  |normal contact work| < 1e-12 E0: "
              << check(std::abs(normal_work) < 1e-12 * E0) << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  collide(false);
  collide(true);
}
