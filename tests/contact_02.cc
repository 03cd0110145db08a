// Gap detection for grain-grain contact ('Contact/Contact detection =
// gap'): a glancing frictionless collision of two elastic disks (radii
// 0.15 m and 0.1 m, E = 100 kPa, rho = 1000 kg/m^3, closing at 1 m/s with
// paths 0.1 m apart, 40 x 40 cells over 1 m, volume weighting on), as in
// benchmarks/contact_energy.py. Shared-node contact corrects the nodes
// both footprints share as soon as the disks are a cell apart, and the
// collision loses about a third of the energy explicitly (measured 30 %)
// and 41 % implicitly; correcting only where the disks' material is less
// than a cell apart loses 11 % explicitly and 35 % implicitly (the lumped
// mass term, which falls with the time step, dominates the rest). For both
// detections and integrators: total momentum is conserved to round-off
// (1e-12 of the momentum of one disk) until a disk reaches a wall, no point
// comes closer than R - dx/2 to the other disk's centre of mass, the disks
// separate before any wall contact, and the energy ledger closes (explicit to
// round-off, implicit to 1 %). The energy after separation is bounded near the
// measured values.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr int dim = 2;
  using PP          = gmpm::PointProperties<dim>;

  void
  collide(const std::string &integrator,
          const std::string &detection,
          const double       max_loss)
  {
    const std::string name = "contact_02_" + integrator + "_" +
                             (detection == "gap" ? "gap" : "shared_node");
    write_file(name + ".prm",
               elastic_material("grain", "1e5") + R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 40, 40
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.55
    set Radius = 0.15
    set Velocity = 0.5, 0
  end
  subsection Grain 2
    set Center = 0.7, 0.45
    set Radius = 0.1
    set Velocity = -0.5, 0
  end
end
subsection Time integration
  set Integrator = )" +
                 integrator +
                 R"(
  set End time = 0.5
end
subsection Implicit solver
  set Characteristic velocity = 1
  set Maximum time step factor = 10
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 10
end
subsection Contact
  set Contact detection = )" +
                 detection + R"(
end
)" + output_section(name));
    gmpm::parameters::RunParameters<dim> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
    simulator.initialize();
    const double radius[2] = {0.15, 0.1};
    const double h         = prm.geometry.cell_size()[0];
    const auto s0 = gmpm::measure_grain_motion(simulator.material_points(), 2);
    const Tensor<1, dim> P0  = s0[0].momentum + s0[1].momentum;
    const double         p_A = s0[0].momentum.norm();

    // Per step (row of the statistics): |P - P0|.
    std::vector<double> momentum_change;
    double              min_clearance = 1e300;
    do
      {
        const auto s =
          gmpm::measure_grain_motion(simulator.material_points(), 2);
        momentum_change.push_back((s[0].momentum + s[1].momentum - P0).norm());
        double local = 1e300;
        for (const auto &p : simulator.material_points().handler())
          {
            const unsigned int g = p.get_properties()[PP::grain];
            local =
              std::min(local,
                       (p.get_location() - s[1 - g].centre_of_mass).norm() -
                         (radius[1 - g] - h / 2));
          }
        min_clearance =
          std::min(min_clearance, Utilities::MPI::min(local, MPI_COMM_WORLD));
    } while (simulator.advance());
    simulator.finish();

    const StatisticsTable s(name + "/statistics.csv");
    unsigned int          first_wall = s.size(), last_contact = 0;
    for (unsigned int r = 0; r < s.size(); ++r)
      {
        if (s.at(r, "wall_nodes") > 0 && first_wall == s.size())
          first_wall = r;
        if (s.at(r, "contact_nodes") > 0)
          last_contact = r;
      }
    const double E0          = s.at(0, "total_energy");
    const double loss        = 1 - s.at(first_wall - 1, "total_energy") / E0;
    double       max_balance = 0;
    for (const double b : s.column("energy_balance"))
      max_balance = std::max(max_balance, std::abs(b));
    const double balance_bound = integrator == "explicit" ? 1e-12 : 0.01;
    // The loop measured every step but the last.
    AssertThrow(momentum_change.size() + 1 == s.size(),
                ExcMessage("one statistics row per step expected"));
    const double max_momentum =
      *std::max_element(momentum_change.begin(),
                        momentum_change.begin() +
                          std::min<std::size_t>(first_wall,
                                                momentum_change.size()));

    deallog << integrator << ", " << detection << ":" << std::endl;
    deallog << "  |total momentum change| < 1e-12 |p_A| before the walls: "
            << check(max_momentum < 1e-12 * p_A) << std::endl;
    deallog << "  the disks collided and separated before a wall: "
            << check(last_contact > 0 && last_contact + 1 < first_wall)
            << std::endl;
    deallog << "  no point closer than R - dx/2 to the other centre: "
            << check(min_clearance > 0) << std::endl;
    deallog << "  energy lost by separation = " << loss << ", below "
            << max_loss << ": " << check(loss > 0 && loss < max_loss)
            << std::endl;
    deallog << "  |energy_balance| below " << balance_bound << ": "
            << check(max_balance < balance_bound) << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  collide("explicit", "shared node", 0.32);
  collide("explicit", "gap", 0.12);
  collide("implicit", "shared node", 0.42);
  collide("implicit", "gap", 0.36);
}
