// A moving attached wall: an elastic box touching the right side, which is
// an 'attached wall' sliding up with a velocity ramped linearly to V over
// 0.5 s. The wall carries the box: every point moves with the wall
// velocity, and the box rises by the integral of it, V (t - 0.25 s) (to
// 1 %: positions advance with the end-of-step velocity). A second box away
// from the wall is not attached and stays at rest. With a plain
// frictionless wall sliding the same way the box does not move at all.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include <sstream>

#include "tests.h"

namespace
{
  constexpr double V = 0.01, T = 1.5;
  using PP = gmpm::PointProperties<2>;

  struct Outcome
  {
    double velocity_error; // max |v_p - V| over the wall box's points (m/s)
    double centroid_rise;  // rise of the wall box's centroid (m)
    double other_speed;    // max |v_p| of the other box (m/s)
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
  set Number of grains = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.6, 0.3
    set Upper corner = 1, 0.5
  end
  subsection Grain 2
    set Shape = box
    set Lower corner = 0.1, 0.3
    set Upper corner = 0.3, 0.5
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
         << V << R"(*min(t/0.5, 1)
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

    const double y0 =
      gmpm::measure_grain_motion(simulator.material_points(), 2)[0]
        .centre_of_mass[1];
    while (simulator.advance())
      ;
    double velocity_error = 0, other_speed = 0;
    for (const auto &p : simulator.material_points().handler())
      {
        const double      *q = p.get_properties().data();
        const Tensor<1, 2> v({q[PP::velocity], q[PP::velocity + 1]});
        if (q[PP::grain] == 0)
          velocity_error =
            std::max(velocity_error, (v - Tensor<1, 2>({0., V})).norm());
        else
          other_speed = std::max(other_speed, v.norm());
      }
    return {Utilities::MPI::max(velocity_error, MPI_COMM_WORLD),
            gmpm::measure_grain_motion(simulator.material_points(), 2)[0]
                .centre_of_mass[1] -
              y0,
            Utilities::MPI::max(other_speed, MPI_COMM_WORLD)};
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  const Outcome attached = run("attached wall"), sliding = run("wall");
  const double  rise = V * (T - 0.25);
  deallog << "attached: every point at the wall velocity, |v_p - V| < 1e-12 V: "
          << check(attached.velocity_error < 1e-12 * V) << std::endl;
  deallog << "attached: |rise / (V (t - 0.25 s)) - 1| < 0.01: "
          << check(std::abs(attached.centroid_rise / rise - 1) < 0.01)
          << std::endl;
  deallog << "attached: the box away from the wall stays at rest: "
          << check(attached.other_speed < 1e-12 * V) << std::endl;
  deallog << "frictionless sliding wall: |centroid rise| < 1e-12 V t: "
          << check(std::abs(sliding.centroid_rise) < 1e-12 * V * T)
          << std::endl;
}
