#ifndef gmpm_parameters_stress_diagnostics_h
#define gmpm_parameters_stress_diagnostics_h

#include <deal.II/base/parameter_handler.h>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /**
     * Subsection "Stress diagnostics": the photoelastic fringe value (126)
     * in the particle VTU and the volume-weighted histogram of the
     * in-plane principal stress difference (Fig. 15).
     */
    struct StressDiagnostics
    {
      /** f_no of Eq. (126) (-). */
      double fringe_order;
      /** Number of equal bins on [0, histogram_maximum]. */
      unsigned int histogram_bins;
      /** Upper edge of the last bin (Pa). */
      double histogram_maximum;
      /** The accumulated histogram takes frames with start <= t <= end (s). */
      double accumulation_start;
      double accumulation_end;
      /** The statistics report the area fraction above this (Pa). */
      double threshold;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace parameters
} // namespace gmpm

#endif
