// 'Preconditioner coupling = contact by iterate' against 'contact' in whole
// implicit runs of a loaded granular packing: the ten lowest disks of
// prm/slow_compaction_granular.csv (every one resting on the floor, a side
// wall or two disks) under a rigid piston at 0.1 m/s, theta = 1/2 at
// 100 dt_exp, geometric multigrid rebuilt every 10 steps, 12 steps, with
// the Newton tolerance tightened to 1e-12 so that the two runs can be
// compared (GMRES solves only for what the Newton tolerance needs):
//
// - both converge in every step without halving;
// - with contact coupling, the preconditioner is the Jacobian of the
//   branch of the Newton iterate at which it was probed; the contacts that
//   close or open between iterates make it a poor one at the next iterate
//   (measured 41.6 GMRES iterations per Newton iteration). By iterate, the
//   contact and wall corrections' part is recomposed at every iterate:
//   fewer than half the GMRES iterations per Newton iteration (measured
//   15.3) and fewer than half the residual evaluations (measured 1104
//   against 2582; the probing is per grain, 18 evaluations instead of 36
//   to 72, and the composition costs one transfer per Newton iteration);
// - the two runs solve the same equations: the final strain energy agrees
//   to 2e-7 (measured 2.4e-8) and the total energy to 1e-8;
// - with 'Preconditioner = direct' (the sparse LU of the composed
//   Jacobian), GMRES needs 1.49 iterations per Newton iteration (bound 2)
//   and 228 residual evaluations, and the run ends in the same state
//   (strain energy to 2e-7, measured 4.1e-8).
// - with 'Preconditioner refresh threshold = 5' as well, the composed
//   Jacobian and its LU are kept from one Newton iterate to the next while
//   GMRES needs at most 5 iterations: fewer compositions than half the
//   Newton iterations (every iterate composes without the threshold), the
//   same convergence without halving and the same final state (strain
//   energy to 2e-7 of contact's).
//
// On two ranks the counts differ slightly from one rank's (at a tolerance
// of 1e-12 the round-off of the distributed sums decides some contact
// switches), and the same checks hold.

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  /** The ten lowest disks of the shipped packing, as a packing file. */
  std::string
  lowest_disks()
  {
    std::istringstream       in(shipped_scene("slow_compaction_granular.csv"));
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#')
        rows.push_back(line);
    std::string packing;
    for (const unsigned int k : {3, 0, 4, 1, 2, 5, 8, 7, 6, 14})
      packing += rows.at(k) + "\n";
    return packing;
  }


  const std::string scene = R"(
set Dimension = 2
subsection Geometry
  set Upper corner    = 8e-3, 2.9e-3
  set Number of cells = 80, 29
end
)" + photoelastic_material() +
                            R"(subsection Grains
  set Number of grains = 1
  set Points per cell  = 2
  subsection Grain 1
    set Shape               = box
    set Lower corner        = 0, 2.4545e-3
    set Upper corner        = 8e-3, 2.85e-3
    set Material            = photoelastic
    set Prescribed velocity = 0; -0.1*min(t/1e-5, 1)
  end
  subsection Grain set
    set Type = file
    set File = implicit_contact_02.csv
  end
end
subsection Time integration
  set Integrator              = implicit
  set End time                = 1
  set Maximum number of steps = 12
end
subsection Implicit solver
  set Tolerance                       = 1e-12
  set Characteristic velocity         = 0.1
  set Maximum time step factor        = 100
  set Maximum linear iterations       = 100
  set Preconditioner                  = geometric multigrid
  set Preconditioner rebuild interval = 10
end
subsection Boundary
  set Left   = wall
  set Right  = wall
  set Bottom = wall
  set Top    = wall
end
subsection Contact
  set Volume weighting = true
end
)";


  struct Run
  {
    gmpm::RunSummary summary;
    bool             converged;
    double           strain_energy;
    double           total_energy;
    unsigned int     compositions;
  };


  Run
  run(const std::string &coupling,
      const std::string &preconditioner    = "geometric multigrid",
      const unsigned int refresh_threshold = 0)
  {
    const std::string name =
      "implicit_contact_02_" +
      std::string(coupling == "contact"                   ? "contact" :
                  preconditioner == "geometric multigrid" ? "iterate" :
                  refresh_threshold > 0                   ? "direct_kept" :
                                                            "direct");
    write_file(name + ".prm",
               last_settings_only(
                 scene +
                 "subsection Implicit solver\n"
                 "  set Preconditioner coupling = " +
                 coupling + "\n  set Preconditioner = " + preconditioner +
                 "\n  set Preconditioner refresh threshold = " +
                 std::to_string(refresh_threshold) + "\nend\n" +
                 output_section(name)));
    Run                   r{run_to_end(name + ".prm"), false, 0, 0, 0};
    const StatisticsTable statistics(name + "/statistics.csv");
    r.converged     = all_steps_converged(statistics, 1e-10);
    r.strain_energy = statistics.at(statistics.size() - 1, "strain_energy");
    r.total_energy  = statistics.at(statistics.size() - 1, "total_energy");
    for (unsigned int row = 0; row < statistics.size(); ++row)
      r.compositions += statistics.at(row, "preconditioner_compositions");
    deallog << coupling << ", " << preconditioner
            << (refresh_threshold > 0 ?
                  ", refresh threshold " + std::to_string(refresh_threshold) :
                  std::string())
            << ": steps " << r.summary.n_steps << ", Newton "
            << r.summary.newton_iterations << ", GMRES "
            << r.summary.linear_iterations << ", GMRES/Newton " << std::fixed
            << std::setprecision(2)
            << double(r.summary.linear_iterations) / r.summary.newton_iterations
            << std::defaultfloat << std::setprecision(6)
            << ", residual evaluations " << r.summary.residual_evaluations
            << ", compositions " << r.compositions << ", halvings "
            << r.summary.halvings << std::endl;
    return r;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  write_file("implicit_contact_02.csv", lowest_disks());
  const Run contact = run("contact");
  const Run iterate = run("contact by iterate");
  const Run direct  = run("contact by iterate", "direct");
  const Run kept    = run("contact by iterate", "direct", 5);
  deallog << "both converged in 12 steps without halving: "
          << check(
               contact.converged && iterate.converged &&
               contact.summary.n_steps == 12 && iterate.summary.n_steps == 12 &&
               contact.summary.halvings == 0 && iterate.summary.halvings == 0)
          << std::endl;
  const auto per_newton = [](const gmpm::RunSummary &s) {
    return double(s.linear_iterations) / s.newton_iterations;
  };
  const double gmres_ratio =
    per_newton(iterate.summary) / per_newton(contact.summary);
  const double evaluation_ratio = double(iterate.summary.residual_evaluations) /
                                  contact.summary.residual_evaluations;
  deallog << "by iterate / contact: GMRES per Newton iteration "
          << std::setprecision(2) << gmres_ratio << ", residual evaluations "
          << evaluation_ratio << ", both < 0.5: "
          << check(gmres_ratio < 0.5 && evaluation_ratio < 0.5) << std::endl;
  const double strain_difference =
    std::abs(iterate.strain_energy - contact.strain_energy) /
    contact.strain_energy;
  const double total_difference =
    std::abs(iterate.total_energy - contact.total_energy) /
    contact.total_energy;
  deallog << "final strain energy " << std::setprecision(6)
          << contact.strain_energy << " J/m, relative difference < 2e-7: "
          << check(strain_difference < 2e-7) << " (" << std::setprecision(2)
          << strain_difference << ")" << std::endl;
  deallog << "final total energy " << std::setprecision(6)
          << contact.total_energy << " J/m, relative difference < 1e-8: "
          << check(total_difference < 1e-8) << " (" << std::scientific
          << std::setprecision(1) << total_difference << std::defaultfloat
          << ")" << std::endl;
  const double direct_difference =
    std::abs(direct.strain_energy - contact.strain_energy) /
    contact.strain_energy;
  deallog << "direct: converged in 12 steps without halving, GMRES per Newton "
             "iteration "
          << std::setprecision(3) << per_newton(direct.summary)
          << " < 2, strain energy as contact's to 2e-7: "
          << check(direct.converged && direct.summary.n_steps == 12 &&
                   direct.summary.halvings == 0 &&
                   per_newton(direct.summary) < 2 && direct_difference < 2e-7)
          << " (" << std::setprecision(2) << direct_difference << ")"
          << std::endl;
  const double kept_difference =
    std::abs(kept.strain_energy - contact.strain_energy) /
    contact.strain_energy;
  deallog << "direct, refresh threshold 5: converged in 12 steps without "
             "halving, compositions < Newton iterations / 2, strain energy as "
             "contact's to 2e-7: "
          << check(kept.converged && kept.summary.n_steps == 12 &&
                   kept.summary.halvings == 0 &&
                   2 * kept.compositions < kept.summary.newton_iterations &&
                   kept_difference < 2e-7)
          << " (" << kept.compositions << " of "
          << kept.summary.newton_iterations << ", " << std::setprecision(2)
          << kept_difference << ")" << std::endl;
}
