// A moving attached wall: an elastic box touching the right side, which is
// an 'attached wall' sliding up at V. The grain nodes on the wall move with
// it (no slip), so the column of points next to the wall follows it (they
// take 3/4 of the wall velocity by interpolation from a cell whose other
// nodes lag), and the shear drags the whole box up. With a plain
// frictionless wall sliding at V the box does not move at all.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <sstream>

#include "grain_states.h"
#include "tests.h"

namespace
{
  constexpr double V = 0.01, T = 1.5, h = 0.05;
  using PP = gmpm::PointProperties<2>;

  struct Outcome
  {
    double wall_column_rise; // mean rise of the points next to the wall (m)
    double centroid_rise;    // rise of the centroid (m)
  };

  Outcome
  run(const std::string &right_side)
  {
    std::ostringstream text;
    text << R"(
subsection Geometry
  set Number of cells = 20, 20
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
    set Shape = box
    set Lower corner = 0.6, 0.3
    set Upper corner = 1, 0.5
  end
end
subsection Time integration
  set End time = )"
         << T << R"(
  set Time step control = fixed
  set Time step = 5e-3
end
subsection Boundary
  set Right = )"
         << right_side << R"(
  set Right wall velocity = 0; )"
         << V << R"(
end
subsection Output
  set Directory = moving_wall_01_output
  set Progress interval = 0
end
)";
    write_file("moving_wall_01.prm", text.str());
    gmpm::parameters::RunParameters<2> prm;
    prm.read("moving_wall_01.prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.initialize();

    auto wall_column = [&]() {
      std::vector<double> local(2, 0.);
      for (const auto &p : simulator.material_points().handler())
        if (p.get_location()[0] > 1 - h / 2)
          {
            local[0] += p.get_location()[1];
            local[1] += 1;
          }
      std::vector<double> sums(2);
      Utilities::MPI::sum(local, MPI_COMM_WORLD, sums);
      return sums[0] / sums[1];
    };
    const double y0 = wall_column();
    const auto   s0 = grain_states(simulator, 1)[0];
    while (simulator.advance())
      ;
    return {wall_column() - y0,
            grain_states(simulator, 1)[0].centroid[1] - s0.centroid[1]};
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  const Outcome attached = run("attached wall"), sliding = run("wall");
  deallog << "attached: points next to the wall rise by (0.7 .. 1) V t: "
          << check(attached.wall_column_rise > 0.7 * V * T &&
                   attached.wall_column_rise < V * T)
          << std::endl;
  deallog << "attached: the box is dragged up, centroid rise > 0.2 V t: "
          << check(attached.centroid_rise > 0.2 * V * T) << std::endl;
  deallog << "frictionless sliding wall: |centroid rise| < 1e-12 V t: "
          << check(std::abs(sliding.centroid_rise) < 1e-12 * V * T)
          << std::endl;
}
