#ifndef gmpm_parameters_checkpoint_h
#define gmpm_parameters_checkpoint_h

#include <deal.II/base/parameter_handler.h>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** Subsection "Checkpoint": when the run writes checkpoint-NNNNNNN.h5. */
    struct Checkpoint
    {
      /** Simulated time between checkpoints (s); 0: none by time. */
      double interval;
      /** Wall-clock time between checkpoints (s); 0: none by wall time. */
      double wall_time_interval;
      /** How many of the newest checkpoints stay on disk (>= 1). */
      unsigned int keep;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace parameters
} // namespace gmpm

#endif
