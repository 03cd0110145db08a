// A run whose energy or momentum becomes non-finite stops with a message
// naming the quantity, the step and the time (issue 14 item 4), and keeps
// the statistics written so far: the rebounding grain with a density of
// 1e308 kg/m^3, whose grid kinetic energy is inf from the start (before,
// the run ended with exit 0 and inf in the statistics). A prescribed
// velocity that becomes non-finite during the run, log(1e-8 - t), stops it
// with a message naming the parameter and the time (item 5).

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <fstream>

#include "scenes.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  constexpr int dim = 2;
  write_rebounding_grain("nonfinite_01.prm",
                         "nonfinite_01",
                         "  set End time = 2e-8\n",
                         "",
                         "    set Density = 1e308\n");
  gmpm::parameters::RunParameters<dim> prm;
  prm.read("nonfinite_01.prm");
  std::string message;
  try
    {
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.run();
    }
  catch (const ExceptionBase &e)
    {
      message = e.what();
    }
  const bool   named = message.find("Step 0, t = 0 s: grid_kinetic_energy is "
                                    "inf") != std::string::npos;
  unsigned int rows  = 0;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ifstream statistics("nonfinite_01/statistics.csv");
      std::string   header;
      std::getline(statistics, header);
      for (std::string line; std::getline(statistics, line);)
        rows += !line.empty();
    }
  deallog << "stops on every rank naming grid_kinetic_energy, step and time: "
          << check(Utilities::MPI::min(named ? 1u : 0u, MPI_COMM_WORLD) == 1)
          << std::endl;
  deallog << "the statistics row of the step is kept: "
          << check(Utilities::MPI::broadcast(MPI_COMM_WORLD, rows, 0) == 1)
          << std::endl;

  write_rebounding_grain("nonfinite_01_driven.prm",
                         "nonfinite_01_driven",
                         "  set End time = 2e-8\n");
  gmpm::parameters::RunParameters<dim> driven;
  driven.read("nonfinite_01_driven.prm");
  driven.grains.grains[0].prescribed_velocity = "0; log(1e-8 - t)";
  message.clear();
  try
    {
      gmpm::Simulator<dim> simulator(driven, MPI_COMM_WORLD);
      simulator.run();
    }
  catch (const ExceptionBase &e)
    {
      message = e.what();
    }
  // deal.II wraps the message over indented lines: join them.
  std::string joined;
  for (const char c : message)
    if (c == '\n' || c == ' ')
      {
        if (!joined.empty() && joined.back() != ' ')
          joined += ' ';
      }
    else
      joined += c;
  deallog << "a prescribed velocity that turns nan stops the run naming it "
             "and the time: "
          << check(joined.find("'Grains/Grain 1/Prescribed velocity' gives "
                               "velocity component 2") != std::string::npos &&
                   joined.find("nan at t = 1.02964e-08 s") != std::string::npos)
          << std::endl;
}
