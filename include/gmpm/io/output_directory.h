#ifndef gmpm_io_output_directory_h
#define gmpm_io_output_directory_h

#include <mpi.h>
#include <optional>
#include <string>

namespace gmpm
{
  /**
   * Make @p directory ready for a run before anything is written (rank 0):
   * create it, check that a file can be written there, and remove what an
   * earlier run left that this run would not overwrite: the VTU frames
   * (particles-*, grid-*) and histogram files numbered from
   * @p first_stale_frame on, and the checkpoints of steps after
   * @p resumed_step (all of them for a run that is not resumed). Collective;
   * throws a message naming the directory.
   */
  void
  prepare_output_directory(const std::string                &directory,
                           const unsigned int                first_stale_frame,
                           const std::optional<unsigned int> resumed_step,
                           const MPI_Comm                    communicator);

  /** The name of the checkpoint of step @p step in @p directory. */
  std::string
  checkpoint_name(const std::string &directory, const unsigned int step);

  /** Remove all but the @p keep newest checkpoints of @p directory (rank 0).
   */
  void
  remove_old_checkpoints(const std::string &directory,
                         const unsigned int keep,
                         const MPI_Comm     communicator);
} // namespace gmpm

#endif
