#ifndef gmpm_simulator_interruption_h
#define gmpm_simulator_interruption_h

#include <stdexcept>
#include <string>

namespace gmpm
{
  /**
   * From now on SIGTERM and SIGINT (a queue's time limit, Ctrl-C) do not
   * kill the process: they are recorded, and the simulator finishes its
   * current step, writes a checkpoint and the output series, and stops
   * with RunInterrupted. Forgets a signal caught before.
   */
  void
  catch_interruptions();

  /** The signal caught since catch_interruptions() (0: none). */
  int
  caught_signal();

  /** "SIGTERM", "SIGINT" or "signal N". */
  std::string
  signal_name(const int signal);

  /** A run stopped by a signal after writing its checkpoint. */
  class RunInterrupted : public std::runtime_error
  {
  public:
    RunInterrupted(const int signal, const std::string &message);

    /** The signal that stopped the run. */
    int
    signal() const;

  private:
    int caught;
  };
} // namespace gmpm

#endif
