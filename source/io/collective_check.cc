#include <gmpm/io/collective_check.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cerrno>
#include <cstring>
#include <ostream>

namespace gmpm
{
  using namespace dealii;

  void
  collective_check(const std::string &failure, const MPI_Comm communicator)
  {
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
    const unsigned int failed_rank =
      Utilities::MPI::min(failure.empty() ?
                            n_ranks :
                            Utilities::MPI::this_mpi_process(communicator),
                          communicator);
    if (failed_rank == n_ranks)
      return;
    const std::string message =
      Utilities::MPI::broadcast(communicator, failure, failed_rank);
    AssertThrow(false, ExcMessage(message));
  }


  std::string
  write_failure(const std::ostream &out, const std::string &filename)
  {
    if (out.good())
      return "";
    return "Cannot write <" + filename + ">: " + std::strerror(errno) + ".";
  }
} // namespace gmpm
