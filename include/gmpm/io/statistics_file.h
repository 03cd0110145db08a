#ifndef gmpm_io_statistics_file_h
#define gmpm_io_statistics_file_h

#include <gmpm/diagnostics/statistics.h>

#include <fstream>
#include <mpi.h>
#include <optional>
#include <string>
#include <vector>

namespace gmpm
{
  /**
   * The name of a side file of the table @p filename (its column
   * documentation, a summary): @p filename without ".csv", then @p ending.
   */
  std::string
  side_file(const std::string &filename, const std::string &ending);


  /**
   * A statistics table as CSV: one header row of column names, then one
   * comma separated row per record, so that pandas.read_csv and ParaView's
   * CSV reader read it as it is. The meaning and unit of each column go to
   * the side file side_file(filename, "_columns.txt"). Written by
   * rank 0 and flushed row by row, so an interrupted run keeps every row it
   * computed; a failed write (a full disk) stops the run on every rank
   * with a message naming the file.
   */
  class StatisticsFile
  {
  public:
    /**
     * Open @p filename (rank 0) and write the header of @p columns.
     * With @p continue_after_step (a resumed run), keep the header and the
     * rows up to that step (the first column) of an existing file and
     * append to it; rows of later steps, from the run that was interrupted,
     * are dropped. Collective.
     */
    StatisticsFile(const std::string                &filename,
                   const Statistics                 &columns,
                   const unsigned int                precision,
                   const MPI_Comm                    communicator,
                   const std::string                &title,
                   const std::optional<unsigned int> continue_after_step = {});

    /**
     * One row: the values of @p row, which has the entries of the columns
     * and a value for each. Collective.
     */
    void
    write_row(const Statistics &row);

  private:
    /** Rank 0: open the file and write @p header; the failure or "". */
    std::string
    open(const std::string                &header,
         const std::optional<unsigned int> continue_after_step);

    const std::string  filename;
    const unsigned int n_columns;
    const unsigned int precision;
    const MPI_Comm     communicator;
    const bool         is_root;
    std::ofstream      out;
  };
} // namespace gmpm

#endif
