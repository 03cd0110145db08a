// Slow compaction at a coarse resolution (issue 13): prm/slow_compaction.prm
// (five elastic disks under a piston at 0.1 m/s, ramped over 10 us, to
// 0.5 ms, about 21 P-wave crossings of the column; volume weighting relaxed
// over tau_V = 0.25 dx / c) on a grid of twice the spacing (18 x 88 cells,
// disks 16 cells across), explicit at alpha = 0.25 and implicit theta = 1/2
// at 100 dt_exp (steps of 7.3 us, a third of a crossing), with the scene's
// solver: the sparse LU of the Jacobian composed by iterate, kept while
// GMRES needs at most 10 iterations (the geometric multigrid on the
// contact-coupled operator, capped at 20 GMRES iterations, halves dt 6
// times at this step, where the contact corrections are nearly full).
// The piston force (grain 6,
// contact_force_y) still carries the stress waves the contacts excite, so
// its value at the last step is a phase of them; the final force compared
// is its time average (trapezoidal) over the last fifth of the run, 100 us
// or four crossings. Checked: both runs reach the end, the implicit one
// with every step converged and no halving, and the final forces agree
// within 1 % (measured 0.21 %; 0.63 % with the paper's volume weighting,
// tau_V = 0).

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr double end_time = 5e-4;

  /** The output directory of the run with @p integrator. */
  std::string
  directory_of(const std::string &integrator)
  {
    return "slow_compaction_01_" + integrator;
  }

  /** Run the coarse column with @p integrator to its end. */
  gmpm::RunSummary
  run(const std::string &integrator)
  {
    const std::string name = directory_of(integrator);
    write_file(
      name + ".prm",
      last_settings_only(
        shipped_scene("slow_compaction.prm") + R"(
subsection Geometry
  set Number of cells = 18, 88
end
subsection Time integration
  set Integrator = )" +
        integrator + R"(
end
subsection Implicit solver
  set Theta                    = 0.5
  set Maximum time step factor = 100
end
)" +
        output_section(name,
                       "  set Output interval = 0\n  set Write grid = false\n"
                       "  set Write grain statistics = true\n")));
    const gmpm::RunSummary summary = run_to_end(name + ".prm");
    AssertThrow(std::abs(summary.end_time - end_time) < 1e-15,
                ExcMessage(integrator + " run ended at t = " +
                           std::to_string(summary.end_time)));
    return summary;
  }

  /** Time average (trapezoidal) of the piston's contact_force_y over the
   *  last fifth of the run. */
  double
  final_piston_force(const std::string &directory)
  {
    const StatisticsTable     grains(directory + "/grain_statistics.csv");
    const std::vector<double> grain = grains.column("grain");
    const std::vector<double> time  = grains.column("time");
    const std::vector<double> force = grains.column("contact_force_y");
    double impulse = 0, previous_t = -1, previous_F = 0, from = -1;
    for (unsigned int r = 0; r < grain.size(); ++r)
      if (grain[r] == 6 && time[r] >= 0.8 * end_time - 1e-12)
        {
          if (previous_t >= 0)
            impulse += 0.5 * (force[r] + previous_F) * (time[r] - previous_t);
          else
            from = time[r];
          previous_t = time[r];
          previous_F = force[r];
        }
    AssertThrow(from >= 0 && previous_t > from,
                ExcMessage("no piston rows in the last fifth of <" + directory +
                           ">"));
    return impulse / (previous_t - from);
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  run("explicit");
  const gmpm::RunSummary implicit = run("implicit");
  const StatisticsTable  statistics(directory_of("implicit") +
                                   "/statistics.csv");
  const double F_explicit = final_piston_force(directory_of("explicit"));
  const double F_implicit = final_piston_force(directory_of("implicit"));
  const double difference = std::abs(F_implicit - F_explicit) / F_explicit;
  deallog << "implicit: " << statistics.size() - 1 << " steps, converged "
          << check(all_steps_converged(statistics, 1e-6)) << ", halvings "
          << implicit.halvings << " " << check(implicit.halvings == 0)
          << std::endl;
  deallog << std::setprecision(5) << "final piston force (mean over the last "
          << "fifth): explicit " << F_explicit << " N/m, implicit "
          << F_implicit << " N/m, relative difference " << std::setprecision(2)
          << difference << ", within 1 %: " << check(difference < 0.01)
          << std::endl;
}
