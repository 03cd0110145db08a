// Time-step convergence of the implicit theta scheme on a smooth, nearly
// linear elastic problem: the block settling on a wall under gravity
// (implicit_scenes.h), run to T = 0.016 s with fixed dt = T/4, T/8, T/16
// (dt = 3.7, 1.9, 0.9 dt_exp at alpha = 1), errors against dt = T/256.
//
// - Error of the centroid (mean point displacement): order 2 for
//   theta = 1/2 and 1 for theta = 1, within 0.25.
// - Largest point error: order > 1.4 for theta = 1/2 and > 0.4 for
//   theta = 1. It is below 2 because the grid velocity a step starts from
//   is the lumped-mass projection of the point velocities, M_L^-1 M v^1,
//   not the v^1 the previous step ended with (FLIP update (43)): the
//   trapezoidal strain (38) then mixes two end velocities that differ by
//   O(dt), a first-order term whose size is the lumping error of (84).
// - The explicit leapfrog at dt = T/256 (dt_exp / 9) agrees with the
//   implicit reference to 1e-2 of the displacement (its staggered start is
//   first order).

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <map>

#include "scenes.h"
#include "tests.h"

using Positions = std::map<types::particle_index, Point<2>>;

/** Positions of the points by id after the run (or before, if !advance). */
Positions
run(const std::string &integrator,
    const double       theta,
    const unsigned int n,
    const bool         advance = true)
{
  const std::string name = "implicit_convergence_01_" + integrator + "_" +
                           std::to_string(theta) + "_" + std::to_string(n);
  write_settling_block(name + ".prm",
                       name,
                       "set Integrator = " + integrator +
                         "\n  set End time = 0.016\n  set Time step "
                         "control = fixed\n  set Time step = " +
                         std::to_string(0.016 / n),
                       "set Theta = " + std::to_string(theta));
  gmpm::parameters::RunParameters<2> prm;
  prm.read(name + ".prm");
  gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
  if (advance)
    simulator.run();
  Positions x;
  for (const auto &p : simulator.material_points().handler())
    x[p.get_id()] = p.get_location();
  return x;
}


double
centroid_distance(const Positions &a, const Positions &b)
{
  Tensor<1, 2> d;
  for (const auto &[id, x] : a)
    d += x - b.at(id);
  return d.norm() / a.size();
}


double
distance(const Positions &a, const Positions &b)
{
  double d = 0;
  for (const auto &[id, x] : a)
    d = std::max(d, x.distance(b.at(id)));
  return d;
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  for (const double theta : {0.5, 1.})
    {
      const Positions     reference = run("implicit", theta, 256);
      std::vector<double> centroid_errors, point_errors;
      for (const unsigned int n : {4, 8, 16})
        {
          const Positions x = run("implicit", theta, n);
          centroid_errors.push_back(centroid_distance(x, reference));
          point_errors.push_back(distance(x, reference));
        }
      const auto orders = [](const std::vector<double> &e) {
        return std::array<double, 2>{
          {std::log2(e[0] / e[1]), std::log2(e[1] / e[2])}};
      };
      const auto centroid_order = orders(centroid_errors);
      const auto point_order    = orders(point_errors);
      std::cerr << "theta " << theta << ": centroid errors "
                << centroid_errors[0] << " " << centroid_errors[1] << " "
                << centroid_errors[2] << " m, orders " << centroid_order[0]
                << " " << centroid_order[1] << "; largest point errors "
                << point_errors[0] << " " << point_errors[1] << " "
                << point_errors[2] << " m, orders " << point_order[0] << " "
                << point_order[1] << std::endl;
      const double expected = theta == 0.5 ? 2 : 1;
      deallog << "theta = " << theta << ": centroid error order " << expected
              << " +- 0.25: "
              << check(std::abs(centroid_order[0] - expected) < 0.25 &&
                       std::abs(centroid_order[1] - expected) < 0.25)
              << std::endl;
      deallog << "theta = " << theta << ": largest point error order > "
              << expected - 0.6 << ": "
              << check(point_order[0] > expected - 0.6 &&
                       point_order[1] > expected - 0.6)
              << std::endl;
      if (theta == 0.5)
        {
          const double sag =
            distance(run("implicit", theta, 256, false), reference);
          const double gap = distance(run("explicit", theta, 256), reference);
          std::cerr << "displacement " << sag << " m, explicit - implicit "
                    << gap << " m" << std::endl;
          deallog << "displaced by more than 5 um: " << check(sag > 5e-6)
                  << std::endl;
          deallog << "explicit within 1e-2 of the displacement: "
                  << check(gap < 1e-2 * sag) << std::endl;
        }
    }
}
