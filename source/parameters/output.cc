#include <gmpm/parameters/output.h>
#include <gmpm/parameters/pattern_tools.h>

#include <filesystem>

namespace gmpm
{
  namespace parameters
  {
    void
    Output::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      {
        prm.declare_entry("Directory",
                          "",
                          Patterns::Anything(),
                          "Directory the run writes to; empty means "
                          "output/<name of the .prm file without .prm>.");
        prm.declare_entry("Output interval",
                          "0",
                          Patterns::Double(0),
                          "Simulated time between output frames (s); the "
                          "initial and final states are always written. 0 "
                          "writes no frames.");
        prm.declare_entry(
          "Format",
          "vtu",
          Patterns::Selection("vtu|hdf5"),
          "Files of the particle and grid frames. 'vtu': NAME-NNNNN.vtu (one "
          "per rank and a .pvtu under MPI) listed in NAME.pvd. 'hdf5': "
          "NAME-NNNNN.h5, one file per frame with every rank's data "
          "(parallel HDF5), listed with the times in NAME.xdmf, which "
          "ParaView opens as one series (XDMF reader).");
        prm.declare_entry("Write particles",
                          "true",
                          Patterns::Bool(),
                          "Write particles-NNNNN.vtu (.pvtu) frames and "
                          "particles.pvd.");
        prm.declare_entry("Write grid",
                          "true",
                          Patterns::Bool(),
                          "Write grid-NNNNN.vtu (.pvtu) frames with nodal "
                          "mass and centre-of-mass velocity, and grid.pvd.");
        prm.declare_entry("Statistics file",
                          "statistics.csv",
                          Patterns::Anything(),
                          "Name of the statistics table inside the output "
                          "directory: CSV with one header row of column "
                          "names and one row per statistics step; the "
                          "meaning and unit of each column are in the side "
                          "file NAME_columns.txt (NAME without '.csv').");
        prm.declare_entry("Statistics interval",
                          "1",
                          Patterns::Integer(1),
                          "Write a statistics row every this many steps "
                          "(and always the first and last).");
        prm.declare_entry(
          "Write stress diagnostics",
          "false",
          Patterns::Bool(),
          "Also measure the stress diagnostics of Section 8.5 (settings in "
          "subsection Stress diagnostics): the statistics columns "
          "mean_stress_difference, max_stress_difference and "
          "fraction_above_threshold, and at every VTU frame "
          "stress_histogram.NNNN.csv and stress_histogram_accumulated.csv "
          "with their _summary.txt side files (Fig. 15). They take a pass "
          "over the points with every statistics row, about 6 % of an "
          "elastic particle-step at Statistics interval = 1 "
          "(benchmarks/feature_cost.py).");
        prm.declare_entry(
          "Write grain statistics",
          "false",
          Patterns::Bool(),
          "Also write grain_statistics.csv (columns documented in "
          "grain_statistics_columns.txt) in the output directory: at every "
          "statistics row, one row per grain with, from the material points, "
          "its mass (kg; kg/m in 2D), centre of mass (m), centre-of-mass "
          "velocity (m/s), angular momentum about the centre of mass "
          "(kg m^2/s; per unit depth in 2D), in 2D its moment of inertia "
          "(kg m^2/m) and mean angular velocity L / I (rad/s), its volume "
          "(m^3; m^2 in 2D) and volume-averaged stress (Pa); and the mean "
          "force of the contact and of the wall corrections on it since the "
          "previous row (N; N/m in 2D; for a driven grain such as a piston, "
          "the reaction of the grains it pushes).");
        prm.declare_entry("Statistics precision",
                          "10",
                          Patterns::Integer(3, 17),
                          "Significant digits of the statistics values.");
        prm.declare_entry("Progress interval",
                          "5",
                          Patterns::Double(0),
                          "Wall-clock seconds between progress lines on the "
                          "terminal; 0 prints none. When not 0, implicit "
                          "runs also print every halving of dt with the "
                          "reason.");
      }
      prm.leave_subsection();
    }


    void
    Output::parse_parameters(ParameterHandler  &prm,
                             const std::string &parameter_file)
    {
      prm.enter_subsection("Output");
      {
        directory = prm.get("Directory");
        if (directory.empty())
          directory =
            "output/" + std::filesystem::path(parameter_file).stem().string();
        output_interval = prm.get_double("Output interval");
        format =
          prm.get("Format") == "hdf5" ? OutputFormat::hdf5 : OutputFormat::vtu;
        write_particles = prm.get_bool("Write particles");
        write_grid      = prm.get_bool("Write grid");
        statistics_file = prm.get("Statistics file");
        require(!statistics_file.empty() &&
                  statistics_file.find('/') == std::string::npos,
                "Output/Statistics file",
                statistics_file,
                "must be a plain file name.");
        statistics_interval      = prm.get_integer("Statistics interval");
        statistics_precision     = prm.get_integer("Statistics precision");
        write_grain_statistics   = prm.get_bool("Write grain statistics");
        write_stress_diagnostics = prm.get_bool("Write stress diagnostics");
        progress_interval        = prm.get_double("Progress interval");
      }
      prm.leave_subsection();
    }
  } // namespace parameters
} // namespace gmpm
