// Output that cannot be written ends the run on every rank (issue 14 items
// 1-3): the rebounding grain with
//
// - an output directory that cannot be created (under /proc): every rank
//   throws, with a message naming the directory and 'Output/Directory';
// - a statistics file on a full disk (/dev/full): every rank throws, with
//   a message naming the file and the system's reason;
// - an output interval far below dt (1e-300 s): the run ends (the next
//   output time is computed, not counted up to) with one frame per step.
//
// Under mpirun a rank left waiting would hang the test instead.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <algorithm>
#include <fstream>

#include "scenes.h"
#include "tests.h"

/**
 * Rank 0's message if every rank threw while running @p name with output
 * to @p directory and the extra Output entries @p output, else "".
 */
std::string
failure(const std::string &name,
        const std::string &directory,
        const std::string &output)
{
  constexpr int dim = 2;
  write_rebounding_grain(name + ".prm",
                         directory,
                         "  set End time = 2e-8\n",
                         "subsection Output\n" + output + "\nend\n");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read(name + ".prm");
  std::string message;
  try
    {
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.run();
    }
  catch (const ExceptionBase &e)
    {
      message = e.get_exc_name() + std::string(": ") + e.what();
      // deal.II wraps the message over lines: join them.
      message = message.substr(message.find("Cannot"));
      message = message.substr(0, message.find("\n\n"));
      std::replace(message.begin(), message.end(), '\n', ' ');
      message.erase(std::unique(message.begin(),
                                message.end(),
                                [](const char a, const char b) {
                                  return a == ' ' && b == ' ';
                                }),
                    message.end());
    }
  const bool everywhere =
    Utilities::MPI::min(message.empty() ? 0u : 1u, MPI_COMM_WORLD) == 1;
  return everywhere ? message : "";
}


int
main(int argc, char **argv)
{
  MPILogInit        log(argc, argv);
  const std::string directory =
    failure("output_errors_01_dir", "/proc/gmpm_output", "");
  deallog << "unwritable directory stops every rank: "
          << check(!directory.empty()) << std::endl;
  deallog << directory << std::endl;

  const std::string full = failure("output_errors_01_full",
                                   "/dev",
                                   "  set Statistics file = full\n"
                                   "  set Output interval = 0");
  deallog << "full disk stops every rank: " << check(!full.empty())
          << std::endl;
  deallog << full << std::endl;

  constexpr int dim = 2;
  write_rebounding_grain("output_errors_01_interval.prm",
                         "output_errors_01_interval",
                         "  set End time = 2e-8\n",
                         "subsection Output\n"
                         "  set Output interval = 1e-300\n"
                         "end\n");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("output_errors_01_interval.prm");
  gmpm::Simulator<dim>   simulator(prm, MPI_COMM_WORLD);
  const gmpm::RunSummary summary = simulator.run();
  unsigned int           frames  = 0;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ifstream pvd("output_errors_01_interval/particles.pvd");
      for (std::string line; std::getline(pvd, line);)
        frames += line.find("<DataSet") != std::string::npos;
    }
  frames = Utilities::MPI::broadcast(MPI_COMM_WORLD, frames, 0);
  deallog << "interval 1e-300 s: the run ends, one frame per step and the "
             "initial one: "
          << check(summary.n_steps > 0 && frames == summary.n_steps + 1) << " ("
          << summary.n_steps << " steps)" << std::endl;
}
