// Output/Write stress diagnostics switches the stress diagnostics of
// Section 8.5 on and off without changing the run: the rebounding grain of
// Section 8.3 (explicit, into the left wall at 100 m/s, VTU frames every
// 0.1 us) to 0.4 us, once with and once without them.
// - With them, the statistics have the columns mean_stress_difference,
//   max_stress_difference and fraction_above_threshold, and every frame its
//   stress_histogram.NNNN.csv (5 frames) and the accumulated histogram; the
//   impact stresses the grain (max sigma_1 - sigma_2 > 0 at the end).
// - Without them, none of those columns and no histogram file.
// - Every other column is the same in both runs, to the last digit.
//@ label debug

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  const std::vector<std::string> stress_columns = {"mean_stress_difference",
                                                   "max_stress_difference",
                                                   "fraction_above_threshold"};

  /** Run the grain with the diagnostics @p on; its statistics. */
  StatisticsTable
  run(const bool on)
  {
    const std::string name = on ? "with" : "without";
    write_rebounding_grain(name + ".prm", name, "set End time = 4e-7");
    std::ifstream      in(name + ".prm");
    std::ostringstream text;
    text << in.rdbuf();
    std::string       scene = text.str();
    const std::string entry = "  set Write stress diagnostics = true\n";
    const auto        at    = scene.find(entry);
    AssertThrow(at != std::string::npos,
                ExcMessage("the scene does not set the stress diagnostics"));
    scene.replace(at,
                  entry.size(),
                  std::string("  set Write stress diagnostics = ") +
                    (on ? "true" : "false") +
                    "\n  set Output interval = 1e-7\n");
    write_file(name + ".prm", scene);

    gmpm::parameters::RunParameters<2> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.run();
    return StatisticsTable(name + "/statistics.csv");
  }

  unsigned int
  histogram_files(const std::string &directory)
  {
    unsigned int n = 0;
    for (const auto &file : std::filesystem::directory_iterator(directory))
      if (file.path().filename().string().rfind("stress_histogram", 0) == 0 &&
          file.path().extension() == ".csv")
        ++n;
    return n;
  }

  bool
  has_column(const StatisticsTable &table, const std::string &name)
  {
    const auto &names = table.column_names();
    return std::find(names.begin(), names.end(), name) != names.end();
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);

  const StatisticsTable with    = run(true);
  const StatisticsTable without = run(false);

  bool all_columns = true, no_columns = true;
  for (const std::string &c : stress_columns)
    {
      all_columns = all_columns && has_column(with, c);
      no_columns  = no_columns && !has_column(without, c);
    }
  deallog << "with: stress columns " << check(all_columns)
          << ", histogram files " << histogram_files("with")
          << " (5 frames + accumulated), max sigma_1 - sigma_2 at the end "
          << with.back("max_stress_difference") / 1e6
          << " MPa: " << check(with.back("max_stress_difference") > 0)
          << std::endl;
  deallog << "without: no stress column " << check(no_columns)
          << ", histogram files " << histogram_files("without") << std::endl;

  bool         same    = with.size() == without.size();
  unsigned int checked = 0;
  for (const std::string &c : without.column_names())
    if (same)
      {
        same = same && with.column(c) == without.column(c);
        ++checked;
      }
  deallog << "the other " << checked << " columns equal in all "
          << without.size() << " rows: " << check(same && checked > 30)
          << std::endl;
}
