#ifndef gmpm_tests_statistics_table_h
#define gmpm_tests_statistics_table_h

// A statistics file of a run (Output/Statistics file or
// grain_statistics.csv, CSV with a header row) read back by column name: rank 0
// reads it and every rank gets the same table, so a check fails on missing data
// on any number of ranks.

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace dealii;

class StatisticsTable
{
public:
  /**
   * Read @p file. Throws if it cannot be read, has no header line of
   * column names or no data row, or a row has the wrong number of values.
   */
  explicit StatisticsTable(const std::string &file)
  {
    std::string error;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      error = read(file);
    error = Utilities::MPI::broadcast(MPI_COMM_WORLD, error, 0);
    AssertThrow(error.empty(), ExcMessage(error));
    names = Utilities::MPI::broadcast(MPI_COMM_WORLD, names, 0);
    rows  = Utilities::MPI::broadcast(MPI_COMM_WORLD, rows, 0);
  }

  /** Number of data rows (the first is step 0 in a run's statistics). */
  unsigned int
  size() const
  {
    return rows.size();
  }

  /** Value of column @p name in row @p r. */
  double
  at(const unsigned int r, const std::string &name) const
  {
    AssertThrow(r < rows.size(),
                ExcMessage("statistics row " + std::to_string(r) +
                           " requested, the file has " +
                           std::to_string(rows.size())));
    return rows[r][index(name)];
  }

  /** Value of column @p name in the last row. */
  double
  back(const std::string &name) const
  {
    return at(rows.size() - 1, name);
  }

  /** The column names, in file order. */
  const std::vector<std::string> &
  column_names() const
  {
    return names;
  }

  /** Every row's value of column @p name. */
  std::vector<double>
  column(const std::string &name) const
  {
    const unsigned int  c = index(name);
    std::vector<double> values;
    for (const auto &row : rows)
      values.push_back(row[c]);
    return values;
  }

private:
  unsigned int
  index(const std::string &name) const
  {
    const auto it = std::find(names.begin(), names.end(), name);
    AssertThrow(it != names.end(),
                ExcMessage("no statistics column named '" + name + "'"));
    return it - names.begin();
  }

  // CSV: the header row lists the column names; data rows follow.
  std::string
  read(const std::string &file)
  {
    std::ifstream in(file);
    if (!in)
      return "cannot read the statistics file <" + file + ">";
    const auto split = [](const std::string &line) {
      std::vector<std::string> fields;
      std::istringstream       row(line);
      for (std::string field; std::getline(row, field, ',');)
        fields.push_back(field);
      return fields;
    };
    std::string line;
    if (std::getline(in, line))
      names = split(line);
    while (std::getline(in, line))
      if (!line.empty())
        {
          rows.emplace_back();
          for (const std::string &field : split(line))
            try
              {
                rows.back().push_back(std::stod(field));
              }
            catch (const std::exception &)
              {
                return "row " + std::to_string(rows.size() - 1) + " of <" +
                       file + "> holds '" + field + "', not a number";
              }
        }
    if (names.empty())
      return "no column names in <" + file + ">";
    if (rows.empty())
      return "no data rows in <" + file + ">";
    for (unsigned int r = 0; r < rows.size(); ++r)
      if (rows[r].size() != names.size())
        return "row " + std::to_string(r) + " of <" + file + "> has " +
               std::to_string(rows[r].size()) + " values for " +
               std::to_string(names.size()) + " columns";
    return "";
  }

  std::vector<std::string>         names;
  std::vector<std::vector<double>> rows;
};

#endif
