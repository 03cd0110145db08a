// A grain far from every wall translates rigidly: after 100 explicit steps
// each point has moved by v t to round-off, the stress stays zero and the
// total energy and momentum are constant to round-off. 2D and 3D. Then a
// box in free fall under gravity: every point's velocity is v0 + g t to
// round-off and the stress stays zero.
//@ label debug

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <boost/serialization/map.hpp>
#include <map>

#include "tests.h"

template <int dim>
void
test(const std::string &prm_text)
{
  using PP               = gmpm::PointProperties<dim>;
  const std::string name = "free_flight_" + std::to_string(dim) + "d.prm";
  write_file(name, prm_text);
  gmpm::parameters::RunParameters<dim> prm;
  prm.read(name);
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);

  // Initial locations of all points (they may change rank).
  std::map<types::particle_index, Point<dim>> local_start, start;
  for (const auto &p : simulator.material_points().handler())
    local_start[p.get_id()] = p.get_location();
  for (const auto &part :
       Utilities::MPI::all_gather(MPI_COMM_WORLD, local_start))
    start.insert(part.begin(), part.end());

  simulator.initialize();
  const gmpm::EnergyBalance<dim> e0                = simulator.energy_balance();
  double                         max_energy_change = 0, max_momentum_change = 0;
  while (simulator.advance())
    {
      const gmpm::EnergyBalance<dim> e = simulator.energy_balance();
      max_energy_change =
        std::max(max_energy_change, std::abs(e.total() - e0.total()));
      max_momentum_change =
        std::max(max_momentum_change, (e.momentum - e0.momentum).norm());
    }
  const double t = simulator.current_time();

  Tensor<1, dim> velocity               = prm.grains.grains[0].velocity;
  double         max_displacement_error = 0, max_stress = 0;
  for (const auto &p : simulator.material_points().handler())
    {
      const Tensor<1, dim> error =
        p.get_location() - (start.at(p.get_id()) + t * velocity);
      max_displacement_error = std::max(max_displacement_error, error.norm());
      max_stress =
        std::max(max_stress,
                 PP::get_tensor(p.get_properties().data(), PP::stress).norm());
    }
  max_displacement_error =
    Utilities::MPI::max(max_displacement_error, MPI_COMM_WORLD);
  max_stress = Utilities::MPI::max(max_stress, MPI_COMM_WORLD);

  const double h = prm.geometry.cell_size()[0];
  deallog << dim << "D: " << e0.n_points << " points, t = " << t << std::endl;
  deallog << "  rigid translation to 1e-12 cells: "
          << check(max_displacement_error < 1e-12 * h) << std::endl;
  deallog << "  |stress| < 1e-9 Pa: " << check(max_stress < 1e-9) << std::endl;
  deallog << "  |E - E0| / E0 < 1e-13: "
          << check(max_energy_change < 1e-13 * e0.total()) << std::endl;
  deallog << "  |P - P0| / |P0| < 1e-13: "
          << check(max_momentum_change < 1e-13 * e0.momentum.norm())
          << std::endl;
}


void
test_gravity()
{
  using PP = gmpm::PointProperties<2>;
  // A soft material (c_P about 1.2 m/s) keeps the fixed step far below the
  // stability limit (alpha = 0.04); the box stays 0.1 m above the floor.
  write_file("free_fall.prm", R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 16, 16
end
subsection Materials
  subsection Material 1
    set Density = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus = 1e3
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.3, 0.5
    set Upper corner = 0.6, 0.7
    set Velocity = 0.1, 0
  end
end
subsection Time integration
  set End time = 0.2
  set Time step control = fixed
  set Time step = 2e-3
  set Gravity = 0, -9.81
end
subsection Output
  set Directory = free_fall
  set Progress interval = 0
end
)");
  gmpm::parameters::RunParameters<2> prm;
  prm.read("free_fall.prm");
  gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  const auto n_points = simulator.material_points().n_global_points();
  while (simulator.advance())
    ;
  simulator.finish();
  const double t = simulator.current_time();
  Tensor<1, 2> expected;
  expected[0]      = 0.1;
  expected[1]      = -9.81 * t;
  double max_error = 0, max_stress = 0;
  for (const auto &p : simulator.material_points().handler())
    {
      const double *q = p.get_properties().data();
      max_error  = std::max(max_error, (PP::get_velocity(q) - expected).norm());
      max_stress = std::max(max_stress, PP::get_tensor(q, PP::stress).norm());
    }
  max_error  = Utilities::MPI::max(max_error, MPI_COMM_WORLD);
  max_stress = Utilities::MPI::max(max_stress, MPI_COMM_WORLD);
  deallog << "free fall: t = " << t << std::endl;
  deallog << "  every point kept (" << n_points << "): "
          << check(simulator.material_points().n_global_points() == n_points)
          << std::endl;
  deallog << "  |v - (v0 + g t)| < 1e-12 m/s: " << check(max_error < 1e-12)
          << std::endl;
  deallog << "  |stress| < 1e-6 Pa: " << check(max_stress < 1e-6) << std::endl;
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  // Elastic disk at 0.4 m/s; in 100 steps of 1e-3 s it moves 0.04 m = 0.64
  // cells, always more than 2 cells from the walls.
  test<2>(R"(
set Dimension = 2
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 16, 16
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
    set Center = 0.45, 0.5
    set Radius = 0.2
    set Velocity = 0.3, -0.2645751311
  end
end
subsection Time integration
  set End time = 1
  set Maximum number of steps = 100
  set Time step control = fixed
  set Time step = 1e-3
end
subsection Output
  set Directory = free_flight_2d
  set Progress interval = 0
end
)");
  test<3>(R"(
set Dimension = 3
subsection Geometry
  set Upper corner = 1, 1, 1
  set Number of cells = 8, 8, 8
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
    set Center = 0.5, 0.5, 0.5
    set Radius = 0.2
    set Velocity = 0.2, -0.1, 0.3
  end
end
subsection Time integration
  set End time = 1
  set Maximum number of steps = 100
  set Time step control = fixed
  set Time step = 1e-3
end
subsection Output
  set Directory = free_flight_3d
  set Progress interval = 0
end
)");
  test_gravity();
}
