#include <gmpm/simulator/interruption.h>

#include <csignal>

namespace gmpm
{
  namespace
  {
    volatile std::sig_atomic_t pending = 0;

    void
    record_signal(const int signal)
    {
      pending = signal;
    }
  } // namespace


  void
  catch_interruptions()
  {
    pending                 = 0;
    struct sigaction action = {};
    action.sa_handler       = record_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGINT, &action, nullptr);
  }


  int
  caught_signal()
  {
    return pending;
  }


  std::string
  signal_name(const int signal)
  {
    if (signal == SIGTERM)
      return "SIGTERM";
    if (signal == SIGINT)
      return "SIGINT";
    return "signal " + std::to_string(signal);
  }


  RunInterrupted::RunInterrupted(const int signal, const std::string &message)
    : std::runtime_error(message)
    , caught(signal)
  {}


  int
  RunInterrupted::signal() const
  {
    return caught;
  }
} // namespace gmpm
