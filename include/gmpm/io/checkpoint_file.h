#ifndef gmpm_io_checkpoint_file_h
#define gmpm_io_checkpoint_file_h

#include <cstdint>
#include <mpi.h>
#include <string>
#include <vector>

namespace gmpm
{
  /**
   * One checkpoint as an HDF5 file of global datasets, written by all
   * ranks together (parallel HDF5, MPI-IO): tables of doubles whose rows
   * come from every rank (the material points), and byte strings written by
   * rank 0 (the serialized run state). The first dataset, "format", names
   * the format and its version, so that a file of another version or
   * another program is refused.
   *
   * Written to NAME.tmp and renamed to NAME when complete: a run that dies
   * while writing never leaves a file that looks like a checkpoint.
   */
  class CheckpointWriter
  {
  public:
    /** Create @p filename.tmp. Collective. */
    CheckpointWriter(const std::string &filename, const MPI_Comm communicator);
    /** Close and remove the temporary file unless commit() was called. */
    ~CheckpointWriter();

    /**
     * Dataset @p name of @p n_columns columns: this rank's rows
     * @p local_rows (row-major), after those of the lower ranks. Collective.
     */
    void
    write_table(const std::string         &name,
                const unsigned int         n_columns,
                const std::vector<double> &local_rows);

    /** Dataset @p name holding rank 0's @p bytes. Collective. */
    void
    write_bytes(const std::string &name, const std::string &bytes);

    /** Close the file and rename it to its final name. Collective. */
    void
    commit();

  private:
    void
    close();

    const std::string filename;
    const MPI_Comm    communicator;
    std::int64_t      file;
  };


  /**
   * A checkpoint written by CheckpointWriter, opened for reading on every
   * rank. A file that is missing, not HDF5, truncated, of another format
   * version or lacking a dataset is refused with a message naming it.
   */
  class CheckpointReader
  {
  public:
    /** Open and check the format. Collective. */
    CheckpointReader(const std::string &filename, const MPI_Comm communicator);
    ~CheckpointReader();

    /** The whole table @p name, which must have @p n_columns columns. */
    std::vector<double>
    read_table(const std::string &name, const unsigned int n_columns) const;

    /** The byte string @p name. */
    std::string
    read_bytes(const std::string &name) const;

    const std::string &
    name() const;

  private:
    const std::string filename;
    std::int64_t      file;
  };

  /** The format written in every checkpoint's dataset "format". */
  extern const char *const checkpoint_format;
} // namespace gmpm

#endif
