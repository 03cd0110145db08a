#include <gmpm/io/statistics_file.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <iomanip>

namespace gmpm
{
  using namespace dealii;

  StatisticsFile::StatisticsFile(const std::string         &filename,
                                 const std::vector<Column> &columns,
                                 const unsigned int         precision,
                                 const MPI_Comm             communicator,
                                 const std::string         &title)
    : n_columns(columns.size())
    , precision(precision)
    , is_root(Utilities::MPI::this_mpi_process(communicator) == 0)
  {
    if (!is_root)
      return;
    out.open(filename);
    AssertThrow(out.good(),
                ExcMessage("Cannot write the statistics file <" + filename +
                           ">."));
    out << "# " << title << "; columns:\n";
    for (unsigned int c = 0; c < columns.size(); ++c)
      out << "# " << std::setw(2) << c + 1 << ' ' << columns[c].name << ": "
          << columns[c].description << '\n';
    out << '#';
    for (const Column &c : columns)
      out << ' ' << c.name;
    out << '\n' << std::flush;
  }


  void
  StatisticsFile::write_row(const std::vector<double> &values)
  {
    Assert(values.size() == n_columns,
           ExcDimensionMismatch(values.size(), n_columns));
    if (!is_root)
      return;
    out << std::setprecision(precision);
    for (unsigned int c = 0; c < values.size(); ++c)
      out << (c ? " " : "") << values[c];
    out << '\n' << std::flush;
  }
} // namespace gmpm
