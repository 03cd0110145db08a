// Checkpoint and resume (issue 15 items 1 and 2): the scene of
// checkpoint_scene.h (contact with friction, a bond that breaks after the
// checkpoint, a plastic grain, a driven piston, gravity), explicit and
// implicit (theta = 1/2 at 5 dt_exp, the preconditioner reused for 3 steps),
// run to its end with a checkpoint at half time; then a copy of its output
// directory is resumed from that checkpoint.
//
// - On as many ranks as the run: the statistics, the grain statistics and
//   the .pvd record's frames are identical to the uninterrupted run's, byte
//   for byte (17 digits).
// - Under mpirun=2 also on another number of ranks: the 2-rank run resumed
//   on one rank, and a 1-rank run resumed on two, agree with the run they
//   continue to 1e-10 (explicit) or 5e-10 (implicit) of each column's
//   largest value (plus 1e-3 for columns that are round-off, such as a
//   momentum of 1e-16). The sums of another number of ranks round
//   differently, and Newton and GMRES carry that into the iterates: the
//   implicit runs differ by up to 1.5e-10 (mean_stress_xy of a grain).

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "checkpoint_scene.h"
#include "tests.h"

namespace
{
  /** Run @p prm_file on @p communicator to its end, from @p checkpoint if
   *  given. */
  void
  run(const std::string &prm_file,
      const MPI_Comm     communicator,
      const std::string &checkpoint = "")
  {
    gmpm::parameters::RunParameters<2> prm;
    prm.read(prm_file);
    gmpm::Simulator<2> simulator(prm, communicator);
    simulator.run(checkpoint);
  }

  const std::string half_time = R"(
subsection Checkpoint
  set Interval = 1.5e-4
end
)";

  /** The scene run with checkpoints into @p directory on @p communicator
   *  (ranks outside it wait). */
  void
  uninterrupted(const std::string &directory,
                const bool         implicit,
                const MPI_Comm     communicator)
  {
    write_file(directory + ".prm",
               checkpoint_scene(directory, implicit, half_time));
    if (communicator != MPI_COMM_NULL)
      run(directory + ".prm", communicator);
    MPI_Barrier(MPI_COMM_WORLD);
  }

  /** Copy @p from to @p to and resume it on @p communicator from its
   *  checkpoint at half time. */
  void
  resumed(const std::string &from,
          const std::string &to,
          const bool         implicit,
          const MPI_Comm     communicator)
  {
    copy_directory(from, to);
    write_file(to + ".prm", checkpoint_scene(to, implicit, half_time));
    const std::vector<std::string> found = checkpoints(to);
    AssertThrow(found.size() == 2,
                ExcMessage("expected the checkpoints at half time and at the "
                           "end in <" +
                           to + ">, found " + std::to_string(found.size())));
    if (communicator != MPI_COMM_NULL)
      run(to + ".prm", communicator, found.front());
    MPI_Barrier(MPI_COMM_WORLD);
  }

  /** Whether two files have the same text, on every rank. */
  bool
  same_text(const std::string &a, const std::string &b)
  {
    int same = 0;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      same = !file_text(a).empty() && file_text(a) == file_text(b);
    return Utilities::MPI::broadcast(MPI_COMM_WORLD, same, 0);
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit         log(argc, argv);
  const unsigned int rank    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const MPI_Comm     world   = MPI_COMM_WORLD;

  for (const bool implicit : {false, true})
    {
      const std::string name = implicit ? "implicit" : "explicit";
      uninterrupted(name, implicit, world);
      resumed(name, name + "_resumed", implicit, world);
      const StatisticsTable full(name + "/statistics.csv");
      const StatisticsTable grains(name + "/grain_statistics.csv");
      const unsigned int    half_step =
        std::stoul(checkpoints(name).front().substr(name.size() + 12, 7));
      deallog << name << ": " << full.size() - 1
              << " steps, checkpoint at step " << half_step << ", "
              << static_cast<int>(full.back("debonded_pairs"))
              << " bond broken, plastic dissipation "
              << full.back("plastic_dissipation") << " J/m" << std::endl;
      deallog << name << " resumed on as many ranks, identical to the "
              << "uninterrupted run: statistics "
              << check(same_text(name + "/statistics.csv",
                                 name + "_resumed/statistics.csv"))
              << ", grain statistics "
              << check(grains.size() > 0 &&
                       same_text(name + "/grain_statistics.csv",
                                 name + "_resumed/grain_statistics.csv"))
              << ", frames "
              << check(pvd_frames(name + "/particles.pvd") ==
                       pvd_frames(name + "_resumed/particles.pvd"))
              << std::endl;

      if (n_ranks == 2)
        {
          MPI_Comm serial;
          MPI_Comm_split(world, rank == 0 ? 0 : MPI_UNDEFINED, 0, &serial);
          resumed(name, name + "_2to1", implicit, serial);
          uninterrupted(name + "_serial", implicit, serial);
          resumed(name + "_serial", name + "_1to2", implicit, world);
          if (serial != MPI_COMM_NULL)
            MPI_Comm_free(&serial);
          const double tolerance = implicit ? 5e-10 : 1e-10, floor = 1e-3;
          deallog
            << name << " resumed on 1 of 2 ranks, within " << tolerance << ": "
            << check(max_relative_difference(full,
                                             StatisticsTable(
                                               name + "_2to1/statistics.csv"),
                                             floor) <= tolerance &&
                     max_relative_difference(
                       grains,
                       StatisticsTable(name + "_2to1/grain_statistics.csv"),
                       floor) <= tolerance)
            << "; a 1-rank run resumed on 2 ranks: "
            << check(max_relative_difference(
                       StatisticsTable(name + "_serial/statistics.csv"),
                       StatisticsTable(name + "_1to2/statistics.csv"),
                       floor) <= tolerance &&
                     max_relative_difference(
                       StatisticsTable(name + "_serial/grain_statistics.csv"),
                       StatisticsTable(name + "_1to2/grain_statistics.csv"),
                       floor) <= tolerance)
            << std::endl;
        }
    }
}
