#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/interruption.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <iostream>
#include <string>

namespace
{
  void
  print_usage(std::ostream &out)
  {
    out << "Usage: gmpm FILE.prm          run the scene in FILE.prm\n"
        << "       gmpm FILE.prm --resume CHECKPOINT\n"
        << "                              continue the run of FILE.prm from "
           "CHECKPOINT\n"
        << "                              (output/<run>/checkpoint-NNNNNNN.h5)"
           "\n"
        << "       gmpm --print-parameters  every parameter with default and "
           "documentation\n"
        << "       gmpm --help              this text and the parameters\n"
        << "Under MPI: mpirun -np N gmpm FILE.prm\n\n";
  }


  template <int dim>
  void
  run(const std::string &filename,
      const std::string &checkpoint,
      const MPI_Comm     communicator)
  {
    gmpm::parameters::RunParameters<dim> parameters;
    parameters.read(filename);
    gmpm::Simulator<dim> simulator(parameters, communicator);
    gmpm::catch_interruptions();
    simulator.run(checkpoint);
  }
} // namespace


int
main(int argc, char *argv[])
{
  using namespace dealii;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   communicator = MPI_COMM_WORLD;
  const bool root = Utilities::MPI::this_mpi_process(communicator) == 0;

  try
    {
      const std::string argument = argc > 1 ? argv[1] : "";
      const bool        resume =
        argc == 4 && std::string(argv[2]) == "--resume" && argument[0] != '-';
      if ((argc != 2 && !resume) || argument == "--help" || argument == "-h")
        {
          if (root)
            {
              print_usage(argc == 2 ? std::cout : std::cerr);
              gmpm::parameters::print_parameters(argc == 2 ? std::cout :
                                                             std::cerr);
            }
          return argc == 2 ? 0 : 1;
        }
      if (argument == "--print-parameters")
        {
          if (root)
            gmpm::parameters::print_parameters(std::cout);
          return 0;
        }

      const auto        layout = gmpm::parameters::FileLayout::read(argument);
      const std::string checkpoint = resume ? argv[3] : "";
      if (layout.dimension == 2)
        run<2>(argument, checkpoint, communicator);
      else
        run<3>(argument, checkpoint, communicator);
    }
  catch (const gmpm::RunInterrupted &e)
    {
      if (root)
        std::cerr << "\ngmpm: " << e.what() << std::endl;
      return 128 + e.signal();
    }
  catch (const ExceptionBase &e)
    {
      if (root)
        {
          std::cerr << "\ngmpm: error: ";
          e.print_info(std::cerr);
          std::cerr << std::endl;
        }
      return 1;
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << "\ngmpm: error: " << e.what() << std::endl;
      return 1;
    }
  return 0;
}
