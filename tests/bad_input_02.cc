// Bad input files and runs that could never finish are refused with a
// message before anything is written (issue 14 items 4 and 9): a file that
// includes itself (before: SIGSEGV), directly or through another, an
// included device (before: /dev/zero ate the memory), a file that sets
// nothing (before: a default scene of 97 762 steps), an entry set twice
// (before: the last value, silently), an end time of 1e300 s and a bulk
// modulus of 1e308 Pa (before: steps for ever). A grain at 1e6 m/s into a
// wall (item 6; before: all points lost through the wall with exit 0) now
// keeps every point: the point speed limits the time step. Sizes that
// would exhaust the memory (item 8) are refused before anything is
// allocated.
//@ label debug

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <filesystem>

#include "scenes.h"
#include "tests.h"

namespace
{
  /** Read and run @p file; the message it stops with, or "runs". */
  std::string
  outcome(const std::string &file)
  {
    try
      {
        gmpm::parameters::RunParameters<2> prm;
        prm.read(file);
        gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
        simulator.run();
      }
    catch (const ExceptionBase &e)
      {
        return exception_text(e);
      }
    return "runs";
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);

  write_file("bad_input_02_self.prm",
             "set Dimension = 2\ninclude bad_input_02_self.prm\n");
  deallog << "self include: " << outcome("bad_input_02_self.prm") << std::endl;

  write_file("bad_input_02_a.prm",
             "set Dimension = 2\ninclude bad_input_02_b.prm\n");
  write_file("bad_input_02_b.prm",
             "# b includes a\ninclude bad_input_02_a.prm\n");
  deallog << "include cycle: " << outcome("bad_input_02_a.prm") << std::endl;

  write_file("bad_input_02_device.prm", "include /dev/zero\n");
  deallog << "device: " << outcome("bad_input_02_device.prm") << std::endl;

  write_file("bad_input_02_empty.prm", "# only a comment\n\n");
  deallog << "empty: " << outcome("bad_input_02_empty.prm") << std::endl;

  write_rebounding_grain("bad_input_02_twice.prm",
                         "bad_input_02_twice",
                         "  set End time = 1e-7\n",
                         "subsection Time integration\n"
                         "  set End time = 2e-7\n"
                         "end\n");
  deallog << "entry twice: " << outcome("bad_input_02_twice.prm") << std::endl;

  write_rebounding_grain("bad_input_02_end.prm",
                         "bad_input_02_end",
                         "  set End time = 1e300\n");
  deallog << "end time 1e300: " << outcome("bad_input_02_end.prm") << std::endl;

  write_rebounding_grain("bad_input_02_stiff.prm",
                         "bad_input_02_stiff",
                         "  set End time = 2e-6\n",
                         "",
                         "    set Bulk modulus = 1e308\n");
  deallog << "bulk modulus 1e308: " << outcome("bad_input_02_stiff.prm")
          << std::endl;

  // Sizes (item 8): the memory estimate against an explicit 'Memory limit'
  // (the default, the machine's memory, would make the message depend on
  // the machine), too many listed grains, a packing of too many disks.
  write_rebounding_grain("bad_input_02_cells.prm",
                         "bad_input_02_cells",
                         "  set End time = 2e-6\n",
                         "set Memory limit = 8\n",
                         "",
                         "100000");
  deallog << "1e10 cells: " << outcome("bad_input_02_cells.prm") << std::endl;
  write_file("bad_input_02_grains.prm",
             "subsection Grains\n  set Number of grains = 200000\nend\n");
  deallog << "200000 grains: " << outcome("bad_input_02_grains.prm")
          << std::endl;
  write_file("bad_input_02_packing.prm",
             "subsection Geometry\n"
             "  set Upper corner = 1e-3, 1e-3\n"
             "end\n"
             "subsection Grains\n"
             "  set Number of grains = 0\n"
             "  subsection Grain set\n"
             "    set Type = hexagonal packing\n"
             "    set Upper corner = 1e-3, 1e-3\n"
             "    set Radius = 1e-7\n"
             "  end\n"
             "end\n");
  deallog << "packing of radius 1e-7: " << outcome("bad_input_02_packing.prm")
          << std::endl;

  bool written = false;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    for (const std::string name : {"twice", "end", "stiff", "cells"})
      written = written || std::filesystem::exists("bad_input_02_" + name);
  deallog << "no output directory of a refused run: "
          << check(!Utilities::MPI::broadcast(MPI_COMM_WORLD, written, 0))
          << std::endl;

  // 1e6 m/s: the grain crosses its three cells to the left wall in 24 ps
  // (steps of alpha dx / |v| = 2.03e-12 s) and is stopped there, at the
  // shorter steps of the strain-increment limit.
  write_rebounding_grain("bad_input_02_fast.prm",
                         "bad_input_02_fast",
                         "  set End time = 1e-10\n",
                         "",
                         "",
                         "17",
                         "-1e6, 0");
  gmpm::parameters::RunParameters<2> prm;
  prm.read("bad_input_02_fast.prm");
  gmpm::Simulator<2>     simulator(prm, MPI_COMM_WORLD);
  const gmpm::RunSummary summary = simulator.run();
  deallog << "grain at 1e6 m/s: " << summary.n_steps << " steps, "
          << summary.n_points << " of 256 points at t = " << summary.end_time
          << " s, points lost: " << simulator.material_points().n_lost_points()
          << std::endl;
}
