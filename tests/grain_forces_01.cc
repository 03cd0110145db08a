// The contact and wall forces of the grain statistics (contact_force_*,
// wall_force_*: the mean force of the corrections since the previous row).
//
// 1. Momentum balance of every grain: P(T) - P(0) = sum over the rows of
//    (contact + wall force) x (row interval) + M g T, to round-off, in a
//    box resting on a frictionless floor (explicit), a stack of two boxes
//    (implicit theta = 1/2) and a block compressed by a piston (implicit
//    theta = 1), to 1e-12 of M g T or of the piston force x T. Contact
//    conserves momentum at each node, Eq. (11): the contact forces of all
//    grains, the piston's reaction included, sum to zero in every row.
// 2. Statics: the time-mean floor force on the resting box is M g, and in
//    the stack the lower box pushes the upper one up by M_2 g and the floor
//    carries (M_1 + M_2) g (within the residual oscillation's momentum
//    over the run).
// 3. A block (W = H = 0.5 m, E = 1 MPa, nu = 0.3) on a frictionless floor
//    compressed by a rigid piston at 0.01 m/s to 1 % strain in 0.5 s (34
//    wave crossings, theta = 1, 10 dt_exp): uniaxial stress in plane
//    strain, so the piston force grows as F = E' W / H delta with
//    E' = E / (1 - nu^2) = 1.0989 MPa; the slope of the force against the
//    piston displacement over the second half of the loading is checked
//    against it (measured: 1.8 % softer), the floor force against the
//    piston force (0.02 % of the final force apart) and the block's
//    volume-averaged stress against sigma_yy = -F / W, sigma_xx = 0.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <map>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr int    dim = 2;
  constexpr double g   = 9.81;

  void
  run(const std::string &name)
  {
    gmpm::parameters::RunParameters<dim> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
    simulator.run();
  }


  /** The grain statistics of one grain (numbered from 1), row by row. */
  struct GrainHistory
  {
    std::vector<double> time, mass, velocity_y, contact_x, contact_y, wall_y,
      stress_xx, stress_yy;
  };


  std::map<unsigned int, GrainHistory>
  read_grains(const std::string &name)
  {
    const StatisticsTable                table(name + "/grain_statistics.csv");
    std::map<unsigned int, GrainHistory> grains;
    for (unsigned int r = 0; r < table.size(); ++r)
      {
        GrainHistory &h =
          grains[static_cast<unsigned int>(table.at(r, "grain"))];
        h.time.push_back(table.at(r, "time"));
        h.mass.push_back(table.at(r, "mass"));
        h.velocity_y.push_back(table.at(r, "velocity_y"));
        h.contact_x.push_back(table.at(r, "contact_force_x"));
        h.contact_y.push_back(table.at(r, "contact_force_y"));
        h.wall_y.push_back(table.at(r, "wall_force_y"));
        h.stress_xx.push_back(table.at(r, "mean_stress_xx"));
        h.stress_yy.push_back(table.at(r, "mean_stress_yy"));
      }
    return grains;
  }


  /** Integral over the run of a force column (piecewise constant rows). */
  double
  impulse(const GrainHistory &h, const std::vector<double> &force)
  {
    double sum = 0;
    for (unsigned int r = 1; r < h.time.size(); ++r)
      sum += force[r] * (h.time[r] - h.time[r - 1]);
    return sum;
  }


  /**
   * |P_y(T) - P_y(0) - (contact + wall impulse) - M g_y T| of grain @p h
   * under gravity @p g_y (N s/m).
   */
  double
  momentum_balance_error(const GrainHistory &h, const double g_y)
  {
    const double M = h.mass[0], T = h.time.back();
    const double dP = M * (h.velocity_y.back() - h.velocity_y[0]);
    return std::abs(dP - impulse(h, h.contact_y) - impulse(h, h.wall_y) -
                    M * g_y * T);
  }


  /** Largest |sum of the grains' contact forces| of a row, over @p scale. */
  double
  max_contact_sum(const std::map<unsigned int, GrainHistory> &grains,
                  const double                                scale)
  {
    double largest = 0;
    for (unsigned int r = 0; r < grains.begin()->second.time.size(); ++r)
      {
        double sum_x = 0, sum_y = 0;
        for (const auto &grain : grains)
          {
            sum_x += grain.second.contact_x[r];
            sum_y += grain.second.contact_y[r];
          }
        largest = std::max(largest, std::hypot(sum_x, sum_y) / scale);
      }
    return largest;
  }


  void
  write_piston(const std::string &name)
  {
    write_file(name + ".prm",
               R"(
subsection Geometry
  set Upper corner = 1.0, 0.75
  set Number of cells = 40, 30
end
)" + elastic_material("block", "1e6") +
                 R"(
subsection Grains
  set Number of grains = 2
  set Points per cell = 2
  subsection Grain 1
    set Shape = box
    set Material = block
    set Lower corner = 0.25, 0
    set Upper corner = 0.75, 0.5
  end
  subsection Grain 2
    set Shape = box
    set Material = block
    set Lower corner = 0.2, 0.5
    set Upper corner = 0.8, 0.6
    set Prescribed velocity = 0; -0.01 * min(t / 0.05, 1)
  end
end
subsection Time integration
  set Integrator = implicit
  set End time = 0.525
end
subsection Implicit solver
  set Theta = 1
  set Preconditioner = geometric multigrid
  set Preconditioner coupling = contact
  set Characteristic velocity = 0.01
  set Maximum time step factor = 10
  set Maximum Newton iterations = 10
  set Maximum linear iterations = 20
end
subsection Boundary
  set Bottom = wall
end
)" +
                 output_section(name,
                                "  set Write grain statistics = true\n"
                                "  set Statistics precision = 15\n"));
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  deallog << std::setprecision(4);

  // The box on the floor, explicit: the balance; its mean floor force
  // differs from M g by the oscillation's momentum at T.
  {
    const std::string name = "grain_forces_01_box";
    write_resting_box(
      name, "explicit", 0, 0, false, "", "  set Statistics precision = 15\n");
    run(name);
    const auto          grains = read_grains(name);
    const GrainHistory &box    = grains.at(1);
    deallog << "resting box, explicit: rows read: "
            << check(box.time.size() > 1000) << std::endl;
    deallog << "  momentum balance error / (M g T) below 1e-12: "
            << check(momentum_balance_error(box, -g) <
                     1e-12 * box.mass[0] * g * box.time.back())
            << std::endl;
  }

  // The stack of two boxes: balance and zero contact sum (implicit),
  // statics (explicit, damped to rest).
  {
    const std::string name = "grain_forces_01_stack";
    write_resting_box(
      name, "implicit", 0, 0, true, "", "  set Statistics precision = 15\n");
    run(name);
    const auto   grains = read_grains(name);
    const double M_2    = grains.at(2).mass[0];
    deallog << "stack, implicit theta = 1/2: rows read: "
            << check(grains.at(1).time.size() > 100) << std::endl;
    for (const unsigned int g_index : {1, 2})
      deallog << "  grain " << g_index
              << ": momentum balance error / (M g T) below 1e-12: "
              << check(momentum_balance_error(grains.at(g_index), -g) <
                       1e-12 * grains.at(g_index).mass[0] * g *
                         grains.at(g_index).time.back())
              << std::endl;
    deallog << "  largest |sum of contact forces| / (M_2 g) below 1e-12: "
            << check(max_contact_sum(grains, M_2 * g) < 1e-12) << std::endl;
  }
  {
    const std::string name = "grain_forces_01_damped_stack";
    write_resting_box(name,
                      "explicit",
                      0,
                      0,
                      true,
                      "  set Damping = viscous\n"
                      "  set Damping coefficient = 200\n",
                      "  set Statistics precision = 15\n");
    run(name);
    const auto          grains = read_grains(name);
    const GrainHistory &lower = grains.at(1), &upper = grains.at(2);
    const double        M_1 = lower.mass[0], M_2 = upper.mass[0];
    deallog << "damped stack at rest, explicit: rows read: "
            << check(lower.time.size() > 1000) << std::endl;
    // Means over the last tenth of the run.
    const auto late_mean = [](const GrainHistory        &h,
                              const std::vector<double> &force) {
      const double T   = h.time.back();
      double       sum = 0, duration = 0;
      for (unsigned int r = 1; r < h.time.size(); ++r)
        if (h.time[r - 1] >= 0.9 * T)
          {
            sum += force[r] * (h.time[r] - h.time[r - 1]);
            duration += h.time[r] - h.time[r - 1];
          }
      return sum / duration;
    };
    const double on_upper = late_mean(upper, upper.contact_y) / (M_2 * g);
    const double on_lower = late_mean(lower, lower.contact_y) / (M_2 * g);
    const double floor    = late_mean(lower, lower.wall_y) / ((M_1 + M_2) * g);
    deallog << "  contact force on the upper box / (M_2 g) - 1 = "
            << on_upper - 1
            << ", below 1e-4: " << check(std::abs(on_upper - 1) < 1e-4)
            << std::endl;
    deallog << "  contact force on the lower box / (M_2 g) + 1 = "
            << on_lower + 1
            << ", below 1e-4: " << check(std::abs(on_lower + 1) < 1e-4)
            << std::endl;
    deallog << "  floor force / ((M_1 + M_2) g) - 1 = " << floor - 1
            << ", below 1e-4: " << check(std::abs(floor - 1) < 1e-4)
            << std::endl;
    deallog << "  floor impulse on the upper box: "
            << impulse(upper, upper.wall_y) << " N s/m" << std::endl;
  }

  // The block under the piston.
  {
    const std::string name = "grain_forces_01_piston";
    write_piston(name);
    run(name);
    const auto          grains = read_grains(name);
    const GrainHistory &block = grains.at(1), &piston = grains.at(2);
    const double        E_prime = 1e6 / (1 - 0.3 * 0.3), W = 0.5, H = 0.5;
    deallog << "block under a piston, implicit theta = 1: rows read: "
            << check(block.time.size() > 100) << std::endl;
    const double F_end = E_prime * W / H * 0.005;
    deallog << "  block: momentum balance error / (F(1 %) T) below 1e-12: "
            << check(momentum_balance_error(block, 0) <
                     1e-12 * F_end * block.time.back())
            << std::endl;
    deallog << "  largest |sum of contact forces| / F(1 %) below 1e-12: "
            << check(max_contact_sum(grains, F_end) < 1e-12) << std::endl;
    // Least-squares slope of F against delta = 0.01 (t - 0.025) over the
    // second half of the loading.
    double       s_d = 0, s_f = 0, s_dd = 0, s_df = 0, worst_floor = 0;
    unsigned int n = 0;
    for (unsigned int r = 1; r < piston.time.size(); ++r)
      if (piston.time[r - 1] >= 0.275)
        {
          const double delta =
            0.01 * (0.5 * (piston.time[r - 1] + piston.time[r]) - 0.025);
          const double F = piston.contact_y[r];
          s_d += delta;
          s_f += F;
          s_dd += delta * delta;
          s_df += delta * F;
          ++n;
          worst_floor =
            std::max(worst_floor, std::abs(block.wall_y[r] - F) / F_end);
        }
    const double slope = (n * s_df - s_d * s_f) / (n * s_dd - s_d * s_d);
    const double ratio = slope / (E_prime * W / H);
    deallog << "  piston force at 1 % strain / (E' W / H 0.005) = "
            << piston.contact_y.back() / F_end << std::endl;
    deallog << "  slope dF / d delta / (E' W / H) = " << ratio
            << ", within 2 % of 1: " << check(std::abs(ratio - 1) < 0.02)
            << std::endl;
    // Uniaxial stress: sigma_yy = -F / W, sigma_xx = 0.
    const double F  = piston.contact_y.back();
    const double yy = block.stress_yy.back() / (-F / W);
    const double xx = block.stress_xx.back() / (F / W);
    deallog << "  block's mean stress at 1 %: sigma_yy / (-F / W) = " << yy
            << ", within 1.5 % of 1: " << check(std::abs(yy - 1) < 0.015)
            << "; sigma_xx / (F / W) = " << xx
            << ", below 1e-3: " << check(std::abs(xx) < 1e-3) << std::endl;
    deallog << "  largest |floor force - piston force| / F(1 %) = "
            << worst_floor << ", below 0.002: " << check(worst_floor < 0.002)
            << std::endl;
  }
  return 0;
}
