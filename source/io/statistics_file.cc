#include <gmpm/io/collective_check.h>
#include <gmpm/io/statistics_file.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <iomanip>

namespace gmpm
{
  using namespace dealii;

  StatisticsFile::StatisticsFile(const std::string &filename,
                                 const Statistics  &columns,
                                 const unsigned int precision,
                                 const MPI_Comm     communicator,
                                 const std::string &title)
    : filename(filename)
    , n_columns(columns.entries().size())
    , precision(precision)
    , communicator(communicator)
    , is_root(Utilities::MPI::this_mpi_process(communicator) == 0)
  {
    if (is_root)
      write_header(columns, title);
    collective_check(is_root ? write_failure(out, filename) : "", communicator);
  }


  void
  StatisticsFile::write_header(const Statistics  &columns,
                               const std::string &title)
  {
    out.open(filename);
    out << "# " << title << "; columns:\n";
    const std::vector<Statistics::Entry> &entries = columns.entries();
    for (unsigned int c = 0; c < entries.size(); ++c)
      {
        out << "# " << std::setw(2) << c + 1 << ' ' << entries[c].name << ": "
            << entries[c].documentation;
        if (!entries[c].unit.empty())
          out << " (" << entries[c].unit << ')';
        out << '\n';
      }
    out << '#';
    for (const Statistics::Entry &c : entries)
      out << ' ' << c.name;
    out << '\n' << std::flush;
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
          out << (c ? " " : "") << values[c].value;
        out << '\n' << std::flush;
      }
    collective_check(is_root ? write_failure(out, filename) : "", communicator);
  }
} // namespace gmpm
