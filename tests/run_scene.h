#ifndef gmpm_tests_run_scene_h
#define gmpm_tests_run_scene_h

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

/** The text of the scene prm/@p file of the source tree (SOURCE_DIR is
 *  the tests' directory, set by deal.II's test macros). */
inline std::string
shipped_scene(const std::string &file)
{
  const std::string path = std::string(SOURCE_DIR) + "/../prm/" + file;
  std::ifstream     in(path);
  AssertThrow(in, dealii::ExcMessage("cannot read <" + path + ">"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}


/**
 * @p text without the 'set' lines that a later 'set' line of the same
 * entry (same subsection path) overrides, as benchmarks/prm_text.py does:
 * gmpm refuses an entry set twice, and a scene followed by overrides sets
 * some twice.
 */
inline std::string
last_settings_only(const std::string &text)
{
  const auto words = [](const std::string &s) {
    std::istringstream in(s);
    std::string        word, joined;
    while (in >> word)
      joined += (joined.empty() ? "" : " ") + word;
    return joined;
  };
  std::vector<std::string> lines, keys;
  std::vector<std::string> path;
  std::istringstream       in(text);
  for (std::string line; std::getline(in, line);)
    {
      const std::string code = words(line.substr(0, line.find('#')));
      std::string       key;
      if (code.rfind("subsection ", 0) == 0)
        path.push_back(code.substr(11));
      else if (code == "end")
        {
          AssertThrow(!path.empty(),
                      dealii::ExcMessage("'end' without 'subsection'"));
          path.pop_back();
        }
      else if (code.rfind("set ", 0) == 0)
        {
          for (const std::string &p : path)
            key += p + "/";
          key += words(code.substr(4, code.find('=') - 4));
        }
      lines.push_back(line);
      keys.push_back(key);
    }
  std::map<std::string, unsigned int> last;
  for (unsigned int i = 0; i < keys.size(); ++i)
    if (!keys[i].empty())
      last[keys[i]] = i;
  std::string result;
  for (unsigned int i = 0; i < lines.size(); ++i)
    if (keys[i].empty() || last[keys[i]] == i)
      result += lines[i] + "\n";
  return result;
}


/**
 * Read the scene @p prm_file (of dimension dim) and run it on
 * MPI_COMM_WORLD to its end; the run's summary (end time, solver totals,
 * halvings).
 */
template <int dim = 2>
gmpm::RunSummary
run_to_end(const std::string &prm_file)
{
  gmpm::parameters::RunParameters<dim> prm;
  prm.read(prm_file);
  gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
  simulator.initialize();
  while (simulator.advance())
    ;
  return simulator.finish();
}

#endif
