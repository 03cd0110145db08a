// Volume weighting under a sustained load, explicit against implicit
// (Contact/Volume weighting time): prm/slow_compaction_granular.prm (36
// disks deposited in a box, under a rigid piston at 0.1 m/s ramped over
// 10 us; frictionless) to 20 us with volume weighting on. Compared: the
// piston force (grain 1, contact_force_y) averaged over 15-20 us, explicit
// at alpha = 0.25 against implicit theta = 1/2 at 10 and 100 dt_exp (the
// scene's solver: contact by iterate, direct).
//
// - tau_V = 0 (Eq. (55) as the paper applies it: the fraction 1 - V_f of
//   the approach passes through a contact node in every correction): the
//   disks interpenetrate faster at larger steps and the implicit force is
//   far below the explicit one (checked: more than 50 % below; measured
//   60 % at 10 dt_exp and 70 % at 100 dt_exp);
// - 'Volume weighting time = 0.25': tau_V = 0.25 dx / c, dt_exp at
//   alpha = 0.25 (the correction a backward-Euler step of a relaxation at
//   the rate V_f / ((1 - V_f) tau_V)): the leak does not depend on the
//   step, and the forces agree (checked: within 1 %; measured 0.47 % and
//   0.23 %).

#include <cmath>

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr double end_time = 2e-5;

  /** The mean piston force over (15 us, 20 us] (N/m) of the run with
   *  @p integrator (explicit, or implicit at @p factor dt_exp) and
   *  relaxation time @p tau (wave crossings of a cell). */
  double
  piston_force(const std::string &integrator,
               const double       factor,
               const double       tau)
  {
    std::ostringstream name;
    name << "volume_weighting_02_" << integrator << "_" << factor << "_"
         << (tau > 0 ? "relaxed" : "paper");
    write_file(name.str() + ".prm",
               last_settings_only(
                 shipped_scene("slow_compaction_granular.prm") + R"(
subsection Grains
  subsection Grain set
    set File = )" +
                 std::string(SOURCE_DIR) +
                 R"(/../prm/slow_compaction_granular.csv
  end
end
subsection Time integration
  set Integrator = )" +
                 integrator +
                 R"(
  set End time   = 2e-5
  set CFL number = 0.25
end
subsection Implicit solver
  set Theta                    = 0.5
  set Maximum time step factor = )" +
                 std::to_string(factor) + R"(
end
subsection Contact
  set Volume weighting      = true
  set Volume weighting time = )" +
                 std::to_string(tau) + R"(
end
)" +
                 output_section(
                   name.str(),
                   "  set Output interval = 0\n  set Statistics interval = 1\n"
                   "  set Write grid = false\n"
                   "  set Write grain statistics = true\n")));
    const gmpm::RunSummary summary = run_to_end(name.str() + ".prm");
    AssertThrow(std::abs(summary.end_time - end_time) < 1e-15 &&
                  summary.halvings == 0,
                ExcMessage(name.str() + " ended at t = " +
                           std::to_string(summary.end_time) + " with " +
                           std::to_string(summary.halvings) + " halvings"));
    // contact_force_y of a row is its mean since the previous row.
    const StatisticsTable     grains(name.str() + "/grain_statistics.csv");
    const std::vector<double> grain   = grains.column("grain");
    const std::vector<double> time    = grains.column("time");
    const std::vector<double> force   = grains.column("contact_force_y");
    double                    impulse = 0, previous_t = -1, duration = 0;
    for (unsigned int r = 0; r < grain.size(); ++r)
      if (grain[r] == 1)
        {
          const double from = std::max(previous_t, 1.5e-5);
          if (previous_t >= 0 && time[r] > from)
            {
              impulse += force[r] * (time[r] - from);
              duration += time[r] - from;
            }
          previous_t = time[r];
        }
    AssertThrow(duration > 4.9e-6,
                ExcMessage("no piston rows over 15-20 us in <" + name.str() +
                           ">"));
    return impulse / duration;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  for (const double tau : {0., 0.25})
    {
      const double F_explicit = piston_force("explicit", 1, tau);
      deallog << (tau > 0 ? "tau_V = 0.25 dx / c" : "tau_V = 0")
              << ": explicit " << std::setprecision(4) << F_explicit << " N/m"
              << std::endl;
      for (const double factor : {10., 100.})
        {
          const double F        = piston_force("implicit", factor, tau);
          const double d        = (F - F_explicit) / F_explicit;
          const bool   expected = tau > 0 ? std::abs(d) < 0.01 : d < -0.5;
          deallog << "  implicit at " << factor << " dt_exp " << F
                  << " N/m, relative difference " << std::setprecision(2) << d
                  << (tau > 0 ? ", within 1 %: " : ", below -50 %: ")
                  << check(expected) << std::setprecision(4) << std::endl;
        }
    }
}
