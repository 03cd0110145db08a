#ifndef gmpm_io_collective_check_h
#define gmpm_io_collective_check_h

#include <mpi.h>
#include <string>

namespace gmpm
{
  /**
   * End an operation that may fail on some ranks only (an output file
   * written by rank 0, or a piece per rank) on all of them: @p failure is
   * this rank's error message, empty if its part succeeded. If any rank
   * failed, every rank throws the message of the lowest failing rank, so
   * that no rank is left waiting in a later collective call and the run
   * stops everywhere with one message. Collective.
   */
  void
  collective_check(const std::string &failure, const MPI_Comm communicator);

  /**
   * The message for a stream @p out that failed while writing @p filename
   * ("Cannot write <filename>: " and the system's reason), or an empty
   * string if it is good.
   */
  std::string
  write_failure(const std::ostream &out, const std::string &filename);
} // namespace gmpm

#endif
