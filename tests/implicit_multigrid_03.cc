// 'Preconditioner coupling = contact' in whole implicit runs, geometric
// multigrid, against the per-grain operator (114) on the same steps:
//
// - a soft block (E = 10 MPa) under a bonded plate 1000 x stiffer on a
//   sticking floor under gravity (48 x 48 cells), 6 steps at 400 dt_exp
//   of the plate: with contact coupling every step converges with no
//   halving at 4.7 GMRES iterations per Newton iteration (bound 5; 3.0
//   on the 120 x 120 grid of benchmarks/stiff_plate.prm); per
//   grain, the bond is missing from the preconditioner, GMRES runs to its
//   cap of 10 and dt is halved (measured 7 times);
// - two blocks meeting across a periodic side with friction, 20 steps of
//   10 dt_exp: the coupled operator needs fewer GMRES iterations per
//   Newton iteration than the per-grain one (measured 3.7 against 6.4).
//
// The counts are printed, so that the run on two ranks is compared with
// the one on one rank.

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

const std::string bonded_plate = bonded_plate_scene(48) + R"(
subsection Time integration
  set Maximum number of steps = 6
end
subsection Implicit solver
  set Characteristic velocity  = 0.1
  set Maximum time step factor = 400
  set Maximum halvings         = 10
end
)";

const std::string periodic_blocks =
  periodic_blocks_scene() + elastic_material("block", "10e6") + R"(
subsection Implicit solver
  set Characteristic velocity = 0.5
end
)";


struct Counts
{
  double             krylov_per_newton;
  unsigned long long halvings;
  bool               converged;
};


Counts
run(const std::string &scene,
    const std::string &coupling,
    const std::string &name)
{
  write_file(name + ".prm",
             scene + R"(
subsection Time integration
  set Integrator = implicit
  set End time   = 10
end
subsection Implicit solver
  set Maximum linear iterations = 10
  set Preconditioner            = geometric multigrid
  set Preconditioner coupling   = )" +
               coupling + "\nend\n" + output_section(name));
  const gmpm::RunSummary summary = run_to_end(name + ".prm");
  const StatisticsTable  statistics(name + "/statistics.csv");
  return {double(summary.linear_iterations) / summary.newton_iterations,
          summary.halvings,
          all_steps_converged(statistics, 1e-6)};
}


/** Runs of @p scene with both couplings, printed; per grain first. */
std::pair<Counts, Counts>
per_grain_and_contact(const std::string &scene,
                      const std::string &name,
                      const std::string &label)
{
  const std::pair<Counts, Counts> c{run(scene, "per grain", name + "_grain"),
                                    run(scene, "contact", name + "_contact")};
  for (const auto &[coupling, counts] : {std::make_pair("per grain", c.first),
                                         std::make_pair("contact", c.second)})
    deallog << label << ", " << coupling << ": GMRES/Newton " << std::fixed
            << std::setprecision(2) << counts.krylov_per_newton << ", halvings "
            << counts.halvings << std::defaultfloat << std::setprecision(6)
            << std::endl;
  return c;
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  const auto [plate_grain, plate_contact] =
    per_grain_and_contact(bonded_plate,
                          "implicit_multigrid_03_plate",
                          "bonded plate");
  deallog << "bonded plate, contact: every step converged, no halving, "
             "GMRES/Newton <= 5: "
          << check(plate_contact.converged && plate_contact.halvings == 0 &&
                   plate_contact.krylov_per_newton <= 5)
          << std::endl;
  deallog << "bonded plate, per grain: dt halved: "
          << check(plate_grain.halvings > 0) << std::endl;

  const auto [blocks_grain, blocks_contact] =
    per_grain_and_contact(periodic_blocks,
                          "implicit_multigrid_03_blocks",
                          "periodic blocks");
  deallog << "periodic blocks: both converged, contact needs fewer GMRES "
             "iterations per Newton iteration: "
          << check(blocks_grain.converged && blocks_contact.converged &&
                   blocks_contact.krylov_per_newton <
                     blocks_grain.krylov_per_newton)
          << std::endl;
}
