// Energy at a contact under a sustained load. An elastic disk (radius 8
// cells, uGIMP, 2 x 2 points per cell) stands on the floor of a box and is
// pressed by a rigid piston (a driven grain) at 1 m/s, ramped over 10 us,
// to 0.3 ms: 2.9 % of its diameter, 64 P-wave crossings, so the loading is
// quasi-static. Nothing in the scene dissipates but the scheme, so the
// energy E = k + s of the disk may not exceed the work W the piston does on
// it, W = int F v dt with F the piston's contact force (its
// contact_force_y) and v its prescribed velocity (trapezoidal rule over the
// steps).
//
// With volume weighting (Eq. (55)) and V_f limited to 1 (the default,
// 'Overlap repulsion = false') neither integrator gains: measured (E - W)/W
// = -6.9 % explicit (alpha = 0.25, the lumped-mass term) and -1.5 %
// implicit (theta = 1/2 at 10 dt_exp). With 'Overlap repulsion = true' (V_f
// up to 2 here, the correction overshooting where the points of disk and
// piston interpenetrate) both gain: +14 % explicit and +4.3 % implicit, where
// theta = 1/2 must not gain; on the grid of half the spacing the explicit
// gain grows without bound (E - W = 179 J/m against W = 147 J/m at 0.3 ms).
// Checked: -9 % <= (E - W)/W <= 0.5 % explicit and -3 % <= (E - W)/W <= 0
// implicit without the overshoot, and (E - W)/W > 5 % explicit and > 2 %
// implicit with it.

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr double end_time = 3e-4;

  /** Write and run the scene with @p integrator and overlap repulsion
   *  @p repulsion; returns its output directory. */
  std::string
  run(const std::string &integrator, const bool repulsion)
  {
    const std::string name =
      "contact_load_01_" + integrator + (repulsion ? "_repulsion" : "_limited");
    write_file(name + ".prm",
               R"(
set Dimension = 2
subsection Geometry
  set Upper corner    = 0.01125, 0.0125
  set Number of cells = 18, 20
  set Shape functions = uGIMP
end
)" + photoelastic_material() +
                 R"(subsection Grains
  set Number of grains = 2
  set Points per cell  = 2
  subsection Grain 1
    set Center   = 0.005625, 0.005
    set Radius   = 0.005
    set Material = photoelastic
  end
  subsection Grain 2
    set Shape               = box
    set Lower corner        = 0, 0.01
    set Upper corner        = 0.01125, 0.01125
    set Material            = photoelastic
    set Prescribed velocity = 0; -min(t/1e-5, 1)
  end
end
subsection Time integration
  set Integrator = )" +
                 integrator +
                 R"(
  set End time   = 3e-4
end
subsection Implicit solver
  set Theta                           = 0.5
  set Maximum time step factor        = 10
  set Characteristic velocity         = 1
  set Maximum linear iterations       = 20
  set Preconditioner                  = geometric multigrid
  set Preconditioner coupling         = contact
  set Preconditioner rebuild interval = 10
end
subsection Contact
  set Volume weighting  = true
  set Overlap repulsion = )" +
                 (repulsion ? "true" : "false") + R"(
end
)" +
                 output_section(name,
                                "  set Output interval = 0\n"
                                "  set Write grain statistics = true\n"));
    const gmpm::RunSummary summary = run_to_end(name + ".prm");
    AssertThrow(std::abs(summary.end_time - end_time) < 1e-15,
                ExcMessage(
                  name + " ended at t = " + std::to_string(summary.end_time)));
    return name;
  }

  /** (E - W) / W at the end of the run in @p directory. */
  double
  energy_excess(const std::string &directory)
  {
    const StatisticsTable     grains(directory + "/grain_statistics.csv");
    const std::vector<double> grain        = grains.column("grain");
    const std::vector<double> time         = grains.column("time");
    const std::vector<double> force        = grains.column("contact_force_y");
    const auto                piston_power = [&](const unsigned int r) {
      return force[r] * std::min(time[r] / 1e-5, 1.); // F times -v_y
    };
    double       W        = 0;
    unsigned int previous = grain.size(), n_rows = 0;
    for (unsigned int r = 0; r < grain.size(); ++r)
      if (grain[r] == 2)
        {
          if (previous < grain.size())
            W += 0.5 * (piston_power(r) + piston_power(previous)) *
                 (time[r] - time[previous]);
          previous = r;
          ++n_rows;
        }
    const StatisticsTable statistics(directory + "/statistics.csv");
    AssertThrow(n_rows == statistics.size() && W > 0,
                ExcMessage("<" + directory + ">: " + std::to_string(n_rows) +
                           " piston rows for " +
                           std::to_string(statistics.size()) +
                           " statistics rows, W = " + std::to_string(W)));
    return (statistics.back("total_energy") - W) / W;
  }
} // namespace

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  deallog << std::setprecision(3);
  const double explicit_limited = energy_excess(run("explicit", false));
  deallog << "explicit, V_f <= 1: (E - W)/W = " << explicit_limited
          << ", within [-9 %, 0.5 %]: "
          << check(explicit_limited >= -0.09 && explicit_limited <= 0.005)
          << std::endl;
  const double implicit_limited = energy_excess(run("implicit", false));
  deallog << "implicit theta = 1/2, V_f <= 1: (E - W)/W = " << implicit_limited
          << ", within [-3 %, 0]: "
          << check(implicit_limited >= -0.03 && implicit_limited <= 0)
          << std::endl;
  const double explicit_repulsion = energy_excess(run("explicit", true));
  deallog << "explicit, overlap repulsion: (E - W)/W = " << explicit_repulsion
          << ", above 5 %: " << check(explicit_repulsion > 0.05) << std::endl;
  const double implicit_repulsion = energy_excess(run("implicit", true));
  deallog << "implicit theta = 1/2, overlap repulsion: (E - W)/W = "
          << implicit_repulsion
          << ", above 2 %: " << check(implicit_repulsion > 0.02) << std::endl;
}
