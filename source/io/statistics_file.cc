#include <gmpm/io/collective_check.h>
#include <gmpm/io/statistics_file.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace gmpm
{
  using namespace dealii;

  namespace
  {
    /** The documentation of each column: number, name, meaning, unit. */
    std::string
    documentation_of(const Statistics &columns, const std::string &title)
    {
      std::ostringstream out;
      out << title << "; columns:\n";
      const std::vector<Statistics::Entry> &entries = columns.entries();
      for (unsigned int c = 0; c < entries.size(); ++c)
        {
          out << std::setw(2) << c + 1 << ' ' << entries[c].name << ": "
              << entries[c].documentation;
          if (!entries[c].unit.empty())
            out << " (" << entries[c].unit << ')';
          out << '\n';
        }
      return out.str();
    }


    /** The CSV header row: the column names. */
    std::string
    header_of(const Statistics &columns)
    {
      std::string header;
      for (const Statistics::Entry &c : columns.entries())
        header += (header.empty() ? "" : ",") + c.name;
      return header + '\n';
    }
  } // namespace


  std::string
  side_file(const std::string &filename, const std::string &ending)
  {
    const std::string suffix = ".csv";
    const bool        is_csv = filename.size() > suffix.size() &&
                        filename.compare(filename.size() - suffix.size(),
                                         suffix.size(),
                                         suffix) == 0;
    return (is_csv ? filename.substr(0, filename.size() - suffix.size()) :
                     filename) +
           ending;
  }


  StatisticsFile::StatisticsFile(
    const std::string                &filename,
    const Statistics                 &columns,
    const unsigned int                precision,
    const MPI_Comm                    communicator,
    const std::string                &title,
    const std::optional<unsigned int> continue_after_step)
    : filename(filename)
    , n_columns(columns.entries().size())
    , precision(precision)
    , communicator(communicator)
    , is_root(Utilities::MPI::this_mpi_process(communicator) == 0)
  {
    AssertThrow(columns.entries().front().name == "step", ExcInternalError());
    std::string failure;
    if (is_root)
      {
        const std::string documentation = side_file(filename, "_columns.txt");
        std::ofstream     side(documentation);
        side << documentation_of(columns, title) << std::flush;
        failure = write_failure(side, documentation);
        if (failure.empty())
          failure = open(header_of(columns), continue_after_step);
      }
    collective_check(failure, communicator);
  }


  std::string
  StatisticsFile::open(const std::string                &header,
                       const std::optional<unsigned int> continue_after_step)
  {
    if (!continue_after_step || !std::filesystem::exists(filename))
      {
        out.open(filename);
        out << header << std::flush;
        return write_failure(out, filename);
      }
    // The rows the resumed run repeats are dropped, via a temporary file.
    std::ifstream in(filename);
    std::string   line, old_header, rows;
    if (std::getline(in, line))
      old_header = line + '\n';
    while (std::getline(in, line))
      if (!line.empty() &&
          std::strtod(line.c_str(), nullptr) <= *continue_after_step)
        rows += line + '\n';
    if (old_header != header)
      return "The statistics file <" + filename +
             "> of the run to resume has other columns than this run "
             "writes; move it away to start it afresh.";
    {
      std::ofstream kept(filename + ".tmp");
      kept << header << rows << std::flush;
      const std::string failure = write_failure(kept, filename + ".tmp");
      if (!failure.empty())
        return failure;
    }
    if (std::rename((filename + ".tmp").c_str(), filename.c_str()) != 0)
      return "Cannot replace <" + filename + ">.";
    out.open(filename, std::ios::app);
    return write_failure(out, filename);
  }


  void
  StatisticsFile::write_row(const Statistics &row)
  {
    const std::vector<Statistics::Entry> &values = row.entries();
    AssertThrow(values.size() == n_columns,
                ExcDimensionMismatch(values.size(), n_columns));
    for (const Statistics::Entry &entry : values)
      AssertThrow(entry.is_set,
                  ExcMessage("The statistics entry '" + entry.name +
                             "' has no value in this row."));
    if (is_root)
      {
        out << std::setprecision(precision);
        for (unsigned int c = 0; c < values.size(); ++c)
          out << (c ? "," : "") << values[c].value;
        out << '\n' << std::flush;
      }
    collective_check(is_root ? write_failure(out, filename) : "", communicator);
  }
} // namespace gmpm
