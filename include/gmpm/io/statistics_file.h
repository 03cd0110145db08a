#ifndef gmpm_io_statistics_file_h
#define gmpm_io_statistics_file_h

#include <fstream>
#include <mpi.h>
#include <string>
#include <vector>

namespace gmpm
{
  /**
   * The per-step statistics table: a header of '#' lines documenting each
   * column (number, name, unit and meaning), then one whitespace separated
   * row per recorded step. Written by rank 0 and flushed row by row, so an
   * interrupted run keeps every row it computed.
   */
  class StatisticsFile
  {
  public:
    struct Column
    {
      std::string name;
      std::string description;
    };

    /** Open @p filename (rank 0) and write the header. */
    StatisticsFile(
      const std::string         &filename,
      const std::vector<Column> &columns,
      const unsigned int         precision,
      const MPI_Comm             communicator,
      const std::string &title = "gmpm statistics: one row per recorded step");

    /** One row; @p values in the order of the columns. */
    void
    write_row(const std::vector<double> &values);

  private:
    const unsigned int n_columns;
    const unsigned int precision;
    const bool         is_root;
    std::ofstream      out;
  };
} // namespace gmpm

#endif
