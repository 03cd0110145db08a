// Slow compaction at a coarse resolution (issue 13): prm/slow_compaction.prm
// (five elastic disks under a piston reaching 0.1 m/s along a cosine ramp
// over 0.2 ms, to 0.5 ms, about 21 P-wave crossings of the column; volume
// weighting relaxed over tau_V = 0.25 dx / c) on a grid of twice the
// spacing (18 x 88 cells, disks 16 cells across), explicit at alpha = 0.25
// and implicit theta = 1/2 at 100 dt_exp (steps of 7.3 us, a third of a
// crossing) and at the scene's 300 dt_exp (22 us), with the scene's
// solver. The loading is quasi-static, so the piston force (grain 6,
// contact_force_y, the mean since the previous row) follows the column's
// stiffness: the curves are compared as the mean force over ten intervals
// of 50 us, from the accumulated impulse, the difference being the largest
// over the intervals relative to the explicit run's largest mean.
// Checked: every run reaches the end, the implicit ones with every step
// converged and no halving; the explicit run is at rest at the end: every
// disk's sum_p V_p sigma_p is that of two opposite loads P a diameter
// apart (-2 R P in yy, 0 in xx) and the floor holds the piston's force,
// within 5e-4 (measured 1.7e-4, 1.4e-4, 1.8e-4); the implicit force curves
// are within 0.1 % (100 dt_exp; measured 0.066 %) and 0.6 % (300 dt_exp;
// measured 0.40 %) of the explicit one, whose last interval is at
// 20.6 kN/m.

#include <algorithm>

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr double       end_time    = 5e-4;
  constexpr unsigned int n_intervals = 10;

  /** Run the coarse column with @p integrator (and, if implicit, steps of
   *  @p factor dt_exp) to its end in the directory @p name. */
  gmpm::RunSummary
  run(const std::string &name,
      const std::string &integrator,
      const unsigned int factor = 0)
  {
    std::string implicit_steps;
    if (factor > 0)
      implicit_steps = "subsection Implicit solver\n"
                       "  set Maximum time step factor = " +
                       std::to_string(factor) + "\nend\n";
    write_file(name + ".prm",
               last_settings_only(
                 shipped_scene("slow_compaction.prm") + R"(
subsection Geometry
  set Number of cells = 18, 88
end
subsection Time integration
  set Integrator = )" +
                 integrator + "\nend\n" + implicit_steps +
                 output_section(name,
                                "  set Output interval = 0\n"
                                "  set Write grid = false\n"
                                "  set Write grain statistics = true\n")));
    const gmpm::RunSummary summary = run_to_end(name + ".prm");
    AssertThrow(std::abs(summary.end_time - end_time) < 1e-15,
                ExcMessage(
                  name + " ended at t = " + std::to_string(summary.end_time)));
    return summary;
  }

  /** The piston's mean contact_force_y over each of n_intervals equal
   *  intervals of [0, end_time]: the accumulated impulse (each row holds the
   *  mean force since the previous row), interpolated linearly to the
   *  interval ends. */
  std::vector<double>
  piston_force_means(const std::string &directory)
  {
    const StatisticsTable     grains(directory + "/grain_statistics.csv");
    const std::vector<double> grain = grains.column("grain");
    const std::vector<double> time  = grains.column("time");
    const std::vector<double> force = grains.column("contact_force_y");
    std::vector<double>       t, impulse;
    for (unsigned int r = 0; r < grain.size(); ++r)
      if (grain[r] == 6)
        {
          impulse.push_back(
            t.empty() ? 0. : impulse.back() + force[r] * (time[r] - t.back()));
          t.push_back(time[r]);
        }
    AssertThrow(t.size() >= 2 && t.front() == 0. &&
                  std::abs(t.back() - end_time) < 1e-15,
                ExcMessage("the piston's rows of <" + directory +
                           "> do not span [0, end time]"));
    const auto impulse_at = [&](const double s) {
      const unsigned int r =
        std::upper_bound(t.begin(), t.end(), s) - t.begin();
      if (r >= t.size())
        return impulse.back();
      return impulse[r - 1] +
             (impulse[r] - impulse[r - 1]) * (s - t[r - 1]) / (t[r] - t[r - 1]);
    };
    std::vector<double> means(n_intervals);
    const double        width = end_time / n_intervals;
    for (unsigned int i = 0; i < n_intervals; ++i)
      means[i] = (impulse_at((i + 1) * width) - impulse_at(i * width)) / width;
    return means;
  }

  /** max_i |F_i - F_ref,i| / max_i |F_ref,i|. */
  double
  curve_difference(const std::vector<double> &F,
                   const std::vector<double> &F_ref)
  {
    double largest = 0, difference = 0;
    for (unsigned int i = 0; i < F.size(); ++i)
      {
        largest    = std::max(largest, std::abs(F_ref[i]));
        difference = std::max(difference, std::abs(F[i] - F_ref[i]));
      }
    return difference / largest;
  }

  /**
   * The statics of the column at the last row of @p directory: a disk at
   * rest loaded by two opposite forces P a diameter 2R apart carries
   * int sigma dV = int x (x) t dS (div sigma = 0), so sum_p V_p sigma_yy,p =
   * -2 R P and sum_p V_p sigma_xx,p = 0 in every disk, and the floor holds
   * the column with the piston's force. Logs the largest
   * |sum V sigma_yy / (-2 R P) - 1| and |sigma_xx / sigma_yy| over the disks
   * and |F_floor / P - 1|, and returns the largest of the three.
   */
  double
  statics_error(const std::string &directory)
  {
    constexpr double          radius = 0.005;
    const StatisticsTable     grains(directory + "/grain_statistics.csv");
    const std::vector<double> step      = grains.column("step");
    const std::vector<double> grain     = grains.column("grain");
    const std::vector<double> volume    = grains.column("volume");
    const std::vector<double> sigma_xx  = grains.column("mean_stress_xx");
    const std::vector<double> sigma_yy  = grains.column("mean_stress_yy");
    const std::vector<double> contact_y = grains.column("contact_force_y");
    const std::vector<double> wall_y    = grains.column("wall_force_y");
    const double last = *std::max_element(step.begin(), step.end());
    double       P = 0, F_floor = 0, lever = 0, shear = 0;
    unsigned int disks = 0;
    for (unsigned int r = 0; r < grain.size(); ++r)
      if (step[r] == last && grain[r] == 6)
        P = contact_y[r];
      else if (step[r] == last && grain[r] == 5)
        F_floor = wall_y[r];
    AssertThrow(P > 0, ExcMessage("no piston force at the last row"));
    for (unsigned int r = 0; r < grain.size(); ++r)
      if (step[r] == last && grain[r] <= 5)
        {
          ++disks;
          lever =
            std::max(lever,
                     std::abs(volume[r] * sigma_yy[r] / (-2 * radius * P) - 1));
          shear = std::max(shear, std::abs(sigma_xx[r] / sigma_yy[r]));
        }
    AssertThrow(disks == 5,
                ExcMessage("the last row has " + std::to_string(disks) +
                           " disks"));
    const double floor = std::abs(F_floor / P - 1);
    deallog << std::setprecision(2) << "  statics at the end: sum V sigma_yy "
            << "against -2 R P " << lever << ", |sigma_xx / sigma_yy| " << shear
            << ", floor force against the piston's " << floor << std::endl;
    return std::max({lever, shear, floor});
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  run("slow_compaction_01_explicit", "explicit");
  const std::vector<double> F_explicit =
    piston_force_means("slow_compaction_01_explicit");
  deallog << std::setprecision(5) << "explicit: final interval "
          << F_explicit.back() << " N/m" << std::endl;
  const double statics = statics_error("slow_compaction_01_explicit");
  deallog << "  within 5e-4: " << check(statics < 5e-4) << std::endl;
  for (const auto &[factor, bound] :
       std::vector<std::pair<unsigned int, double>>{{100, 1e-3}, {300, 6e-3}})
    {
      const std::string name =
        "slow_compaction_01_implicit_" + std::to_string(factor);
      const gmpm::RunSummary    summary = run(name, "implicit", factor);
      const StatisticsTable     statistics(name + "/statistics.csv");
      const std::vector<double> F          = piston_force_means(name);
      const double              difference = curve_difference(F, F_explicit);
      deallog << "implicit at " << factor
              << " dt_exp: " << statistics.size() - 1 << " steps, converged "
              << check(all_steps_converged(statistics, 1e-6)) << ", halvings "
              << summary.halvings << " " << check(summary.halvings == 0)
              << std::endl;
      deallog << std::setprecision(5) << "  final interval " << F.back()
              << " N/m; force curve difference " << std::setprecision(2)
              << difference << ", within " << bound << ": "
              << check(difference < bound) << std::endl;
    }
}
