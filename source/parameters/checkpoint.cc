#include <gmpm/parameters/checkpoint.h>

namespace gmpm
{
  namespace parameters
  {
    void
    Checkpoint::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Checkpoint");
      {
        prm.declare_entry(
          "Interval",
          "0",
          Patterns::Double(0),
          "Simulated time between checkpoints (s): the run writes "
          "checkpoint-NNNNNNN.h5 (NNNNNNN the step) in the output directory "
          "at the first step at or after each multiple. 0 writes none by "
          "simulated time. Resume with 'gmpm FILE.prm --resume CHECKPOINT'. "
          "SIGTERM and SIGINT always write one (after the current step) "
          "before the run stops.");
        prm.declare_entry("Wall time interval",
                          "0",
                          Patterns::Double(0),
                          "Wall-clock seconds between checkpoints; 0 writes "
                          "none by wall time.");
        prm.declare_entry("Keep",
                          "2",
                          Patterns::Integer(1),
                          "How many of the newest checkpoints stay in the "
                          "output directory; older ones are removed.");
      }
      prm.leave_subsection();
    }


    void
    Checkpoint::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Checkpoint");
      {
        interval           = prm.get_double("Interval");
        wall_time_interval = prm.get_double("Wall time interval");
        keep               = prm.get_integer("Keep");
      }
      prm.leave_subsection();
    }
  } // namespace parameters
} // namespace gmpm
