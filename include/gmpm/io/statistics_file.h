#ifndef gmpm_io_statistics_file_h
#define gmpm_io_statistics_file_h

#include <gmpm/diagnostics/statistics.h>

#include <fstream>
#include <mpi.h>
#include <string>
#include <vector>

namespace gmpm
{
  /**
   * A statistics table: a header of '#' lines documenting each column
   * (number, name, meaning and unit of a Statistics entry) and a last one
   * listing the names, then one whitespace separated row per record. Written by
   * rank 0 and flushed row by row, so an interrupted run keeps every row it
   * computed; a failed write (a full disk) stops the run on every rank
   * with a message naming the file.
   */
  class StatisticsFile
  {
  public:
    /**
     * Open @p filename (rank 0) and write the header of @p columns.
     * Collective.
     */
    StatisticsFile(
      const std::string &filename,
      const Statistics  &columns,
      const unsigned int precision,
      const MPI_Comm     communicator,
      const std::string &title = "gmpm statistics: one row per recorded step");

    /**
     * One row: the values of @p row, which has the entries of the columns
     * and a value for each. Collective.
     */
    void
    write_row(const Statistics &row);

  private:
    /** Rank 0: open the file and write the header. */
    void
    write_header(const Statistics &columns, const std::string &title);

    const std::string  filename;
    const unsigned int n_columns;
    const unsigned int precision;
    const MPI_Comm     communicator;
    const bool         is_root;
    std::ofstream      out;
  };
} // namespace gmpm

#endif
