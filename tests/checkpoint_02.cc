// Interruption and bad checkpoints (issue 15 items 1-4), on the scene of
// checkpoint_scene.h (explicit):
//
// - SIGTERM (raised on the last rank only, in the middle of the run) makes
//   every rank finish its step, write a checkpoint and the series, and stop
//   with RunInterrupted naming the signal and the checkpoint; the .pvd is
//   complete XML listing frames that exist, every statistics row parses and
//   the last is the stopped step; resumed, the run's statistics are those of
//   the uninterrupted run, byte for byte.
// - Refused with a message: a checkpoint cut to half its size, a file that
//   is not HDF5, an HDF5 file of another format version, a missing file, a
//   checkpoint of another grid, one of another number of grains, and a
//   checkpoint at the end time of the run.
// - A fresh run into the directory of a longer earlier run leaves neither
//   its stale frames nor its checkpoints; an output directory that is a
//   file is refused before anything is written.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/interruption.h>
#include <gmpm/simulator/simulator.h>

#include <csignal>
#include <filesystem>
#include <hdf5.h>
#include <set>

#include "checkpoint_scene.h"
#include "tests.h"

namespace
{
  /** Read @p prm_file and run it to its end, from @p checkpoint if given. */
  void
  run(const std::string &prm_file, const std::string &checkpoint = "")
  {
    gmpm::parameters::RunParameters<2> prm;
    prm.read(prm_file);
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.run(checkpoint);
  }

  /** The message of the error that resuming @p prm_file from
   *  @p checkpoint throws, or "no error". */
  std::string
  refusal(const std::string &prm_file, const std::string &checkpoint)
  {
    try
      {
        run(prm_file, checkpoint);
      }
    catch (const ExceptionBase &e)
      {
        return exception_text(e);
      }
    return "no error";
  }

  /** The frames of the series @p name in @p directory: the distinct
   *  numbers of its files NAME-NNNNN(.RRRR).vtu and .pvtu. */
  unsigned int
  count_frames(const std::string &directory, const std::string &name)
  {
    std::set<std::string> numbers;
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      {
        const std::string file = entry.path().filename().string();
        if (file.rfind(name + "-", 0) == 0)
          numbers.insert(file.substr(name.size() + 1, 5));
      }
    return numbers.size();
  }

  /** Write an HDF5 file whose "format" names another version (rank 0). */
  void
  write_other_version(const std::string &name)
  {
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        const std::string format = "gmpm checkpoint, format 0";
        const hid_t       file =
          H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        const hsize_t size    = format.size();
        const hid_t   space   = H5Screate_simple(1, &size, nullptr);
        const hid_t   dataset = H5Dcreate2(file,
                                         "format",
                                         H5T_NATIVE_CHAR,
                                         space,
                                         H5P_DEFAULT,
                                         H5P_DEFAULT,
                                         H5P_DEFAULT);
        H5Dwrite(dataset,
                 H5T_NATIVE_CHAR,
                 H5S_ALL,
                 H5S_ALL,
                 H5P_DEFAULT,
                 format.data());
        H5Dclose(dataset);
        H5Sclose(space);
        H5Fclose(file);
      }
    MPI_Barrier(MPI_COMM_WORLD);
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit         log(argc, argv);
  const unsigned int rank    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const bool         root    = rank == 0;

  // The uninterrupted run, without checkpoints.
  write_file("uninterrupted.prm", checkpoint_scene("uninterrupted", false));
  run("uninterrupted.prm");

  // SIGTERM after step 100.
  // A checkpoint interval beyond the end time: one checkpoint at the end.
  write_file(
    "stopped.prm",
    checkpoint_scene("stopped",
                     false,
                     "subsection Checkpoint\n  set Interval = 1\nend\n"));
  {
    gmpm::parameters::RunParameters<2> prm;
    prm.read("stopped.prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    gmpm::catch_interruptions();
    simulator.initialize();
    for (unsigned int step = 0; step < 100; ++step)
      simulator.advance();
    if (rank == n_ranks - 1)
      std::raise(SIGTERM);
    int signal = 0;
    try
      {
        simulator.advance();
      }
    catch (const gmpm::RunInterrupted &e)
      {
        signal = e.signal();
        deallog << e.what() << std::endl;
      }
    deallog << "SIGTERM on rank " << n_ranks - 1
            << " stops every rank after its step: "
            << check(Utilities::MPI::min(signal, MPI_COMM_WORLD) == SIGTERM)
            << std::endl;
  }
  const StatisticsTable stopped("stopped/statistics.csv");
  std::string           pvd = root ? file_text("stopped/particles.pvd") : "";
  pvd                       = Utilities::MPI::broadcast(MPI_COMM_WORLD, pvd, 0);
  unsigned int listed       = 0;
  bool         all_exist    = true;
  for (std::size_t at = pvd.find("file=\""); at != std::string::npos;
       at             = pvd.find("file=\"", at + 1), ++listed)
    all_exist =
      all_exist &&
      std::filesystem::exists(
        "stopped/" + pvd.substr(at + 6, pvd.find('"', at + 6) - at - 6));
  const std::vector<std::string> left = checkpoints("stopped");
  AssertThrow(left.size() == 1, ExcMessage("no checkpoint after SIGTERM"));
  deallog << "after SIGTERM: checkpoint " << left.front()
          << ", last statistics row at step "
          << static_cast<int>(stopped.back("step")) << ", .pvd complete XML: "
          << check(pvd.find("</VTKFile>") != std::string::npos) << ", "
          << listed << " frames listed, all on disk: " << check(all_exist)
          << std::endl;
  gmpm::catch_interruptions(); // forgets the SIGTERM
  run("stopped.prm", left.front());
  deallog << "resumed after SIGTERM, statistics identical to the "
             "uninterrupted run: "
          << check(root ? file_text("stopped/statistics.csv") ==
                            file_text("uninterrupted/statistics.csv") :
                          true)
          << ", frames identical: "
          << check(root ? pvd_frames("stopped/particles.pvd") ==
                            pvd_frames("uninterrupted/particles.pvd") :
                          true)
          << std::endl;

  // Checkpoints that are refused.
  const std::string checkpoint = left.front();
  if (root)
    {
      const std::string whole = file_text(checkpoint);
      std::ofstream("cut.h5") << whole.substr(0, whole.size() / 2);
      std::ofstream("text.h5") << "not a checkpoint\n";
    }
  write_other_version("other_version.h5");
  std::string other_grid = checkpoint_scene("other_grid", false);
  other_grid.replace(other_grid.find("40, 40"), 6, "32, 32");
  write_file("other_grid.prm", other_grid);
  std::string three_grains = checkpoint_scene("three_grains", false);
  three_grains.replace(three_grains.find("set Number of grains = 4"),
                       24,
                       "set Number of grains = 3");
  three_grains.erase(three_grains.find("  subsection Grain 4"),
                     three_grains.find("end\nsubsection Time") -
                       three_grains.find("  subsection Grain 4"));
  write_file("three_grains.prm", three_grains);
  const std::string at_end = checkpoints("stopped").back();
  for (const auto &[what, prm_file, file] :
       std::vector<std::array<std::string, 3>>{
         {"cut to half", "stopped.prm", "cut.h5"},
         {"not HDF5", "stopped.prm", "text.h5"},
         {"another version", "stopped.prm", "other_version.h5"},
         {"missing", "stopped.prm", "missing.h5"},
         {"another grid", "other_grid.prm", checkpoint},
         {"three grains", "three_grains.prm", checkpoint},
         {"at the end time", "stopped.prm", at_end}})
    deallog << what << ": " << refusal(prm_file, file) << std::endl;

  // A shorter fresh run into the directory of the longer one.
  write_file("shorter.prm", checkpoint_scene("stopped", false, "", 1e-4));
  run("shorter.prm");
  deallog << "a shorter run into the same directory leaves "
          << count_frames("stopped", "particles") << " particle frames (" << 3
          << " expected) and " << checkpoints("stopped").size()
          << " checkpoints" << std::endl;

  if (root)
    std::ofstream("a_file") << "x";
  MPI_Barrier(MPI_COMM_WORLD);
  write_file("under_a_file.prm", checkpoint_scene("a_file/run", false));
  deallog << "output directory under a file: "
          << refusal("under_a_file.prm", "") << " Nothing written: "
          << check(std::filesystem::is_regular_file("a_file")) << std::endl;
}
