// Periodic boundaries in both directions: a disk in free flight along the
// diagonal leaves through the top, the right side and the top-right corner
// and enters through the bottom and the left side. Its mass, its number of
// points and its momentum stay unchanged (to round-off) at every step,
// every point keeps the flight velocity (a rigid translation deforms
// nothing, also where the grid fields wrap), and at the end the disk is
// whole again at its start position moved by v t minus one domain length.
//@ label debug

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include <vector>

#include "tests.h"

namespace
{
  /** The number of material points of each of @p n grains, over all ranks. */
  std::vector<unsigned long long>
  points_per_grain(const gmpm::MaterialPoints<2> &points, const unsigned int n)
  {
    std::vector<unsigned long long> count(n, 0);
    for (const auto &p : points.handler())
      ++count[static_cast<unsigned int>(
        p.get_properties()[gmpm::PointProperties<2>::grain])];
    Utilities::MPI::sum(count, MPI_COMM_WORLD, count);
    return count;
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  using PP = gmpm::PointProperties<2>;

  write_file("periodic_01.prm", R"(
subsection Geometry
  set Number of cells = 32, 32
end
subsection Materials
  subsection Material 1
    set Elastic constants = Young and Poisson
    set Young's modulus = 1e3
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  subsection Grain 1
    set Center = 0.8, 0.75
    set Radius = 0.15
    set Velocity = 1, 1
  end
end
subsection Time integration
  set End time = 0.5
  set Time step control = fixed
  set Time step = 5e-3
end
subsection Boundary
  set Left = periodic
  set Right = periodic
  set Bottom = periodic
  set Top = periodic
end
subsection Output
  set Directory = periodic_01_output
  set Progress interval = 0
end
)");
  gmpm::parameters::RunParameters<2> prm;
  prm.read("periodic_01.prm");
  gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();

  const Tensor<1, 2> v({1., 1.});
  const auto s0 = gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
  const unsigned long long n0 =
    points_per_grain(simulator.material_points(), 1)[0];
  double max_mass_change = 0, max_momentum_change = 0, max_velocity_error = 0;
  double min_y = 1, max_y = 0;
  bool   points_inside = true;
  do
    {
      const auto s =
        gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
      max_mass_change =
        std::max(max_mass_change, std::abs(s.mass - s0.mass) / s0.mass);
      max_momentum_change =
        std::max(max_momentum_change,
                 (s.momentum - s0.momentum).norm() / s0.momentum.norm());
      double local_error = 0;
      for (const auto &p : simulator.material_points().handler())
        {
          const double *q = p.get_properties().data();
          local_error     = std::max(
            local_error,
            (Tensor<1, 2>({q[PP::velocity], q[PP::velocity + 1]}) - v).norm());
          for (unsigned int d = 0; d < 2; ++d)
            points_inside = points_inside && p.get_location()[d] >= 0 &&
                            p.get_location()[d] < 1;
          min_y = std::min(min_y, p.get_location()[1]);
          max_y = std::max(max_y, p.get_location()[1]);
        }
      max_velocity_error =
        std::max(max_velocity_error,
                 Utilities::MPI::max(local_error, MPI_COMM_WORLD));
      if (points_per_grain(simulator.material_points(), 1)[0] != n0)
        points_inside = false;
  } while (simulator.advance());
  points_inside = Utilities::MPI::min(points_inside ? 1 : 0, MPI_COMM_WORLD);
  min_y         = Utilities::MPI::min(min_y, MPI_COMM_WORLD);
  max_y         = Utilities::MPI::max(max_y, MPI_COMM_WORLD);

  const auto s1 = gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
  const Tensor<1, 2> expected =
    s0.centre_of_mass + simulator.current_time() * v - Tensor<1, 2>({1., 1.});

  deallog << "points of the disk: " << n0 << std::endl;
  deallog << "the disk spanned both sides at some step: "
          << check(min_y < 0.05 && max_y > 0.95) << std::endl;
  deallog << "all points inside the domain, none lost, every step: "
          << check(points_inside) << std::endl;
  deallog << "|mass change| < 1e-13 every step: "
          << check(max_mass_change < 1e-13) << std::endl;
  deallog << "|momentum change| < 1e-12 |p| every step: "
          << check(max_momentum_change < 1e-12) << std::endl;
  deallog << "max |v_p - v| < 1e-10 |v| every step: "
          << check(max_velocity_error < 1e-10 * v.norm()) << std::endl;
  deallog << "strain energy < 1e-20 kinetic at the end: "
          << check(simulator.energy_balance().strain <
                   1e-20 * simulator.energy_balance().particle_kinetic)
          << std::endl;
  deallog << "centroid at start + v t - (1, 1) within 1e-10: "
          << check((s1.centre_of_mass - expected).norm() < 1e-10) << std::endl;
}
