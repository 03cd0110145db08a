#ifndef gmpm_parameters_output_h
#define gmpm_parameters_output_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** Output/Format: the files of the particle and grid frames. */
    enum class OutputFormat
    {
      vtu,
      hdf5
    };

    /** Subsection "Output". */
    struct Output
    {
      /** Where the run writes; empty: output/<stem of the .prm file>. */
      std::string directory;
      /** Simulated time between VTU frames (s); 0: no VTU output. */
      double       output_interval;
      OutputFormat format;
      bool         write_particles;
      bool         write_grid;
      std::string  statistics_file;
      unsigned int statistics_interval;
      unsigned int statistics_precision;
      /** Write the per-grain table grain_statistics with the statistics. */
      bool write_grain_statistics;
      /** Measure and write the stress diagnostics (Section 8.5). */
      bool write_stress_diagnostics;
      /** Wall-clock seconds between progress lines; 0: none. */
      double progress_interval;

      static void
      declare_parameters(ParameterHandler &prm);
      /** @p parameter_file names the default directory. */
      void
      parse_parameters(ParameterHandler  &prm,
                       const std::string &parameter_file);
    };
  } // namespace parameters
} // namespace gmpm

#endif
