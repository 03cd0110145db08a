#ifndef gmpm_simulator_run_statistics_h
#define gmpm_simulator_run_statistics_h

#include <gmpm/diagnostics/statistics.h>

namespace gmpm
{
  /**
   * The entries of a run's statistics file (Output/Statistics file), one
   * per recorded step, in column order: energies (Section 4.3), momentum,
   * contact and bond counts, the terms of the energy ledger (85), the
   * implicit solver's work (Table I) and, with @p stress_diagnostics, the
   * stress diagnostics (Fig. 15).
   */
  Statistics
  run_statistics(const unsigned int dim, const bool stress_diagnostics);
} // namespace gmpm

#endif
