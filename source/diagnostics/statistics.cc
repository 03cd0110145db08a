#include <gmpm/diagnostics/statistics.h>

#include <deal.II/base/exceptions.h>

namespace gmpm
{
  using namespace dealii;

  void
  Statistics::declare(const std::string &name,
                      const std::string &unit,
                      const std::string &documentation)
  {
    AssertThrow(by_name.count(name) == 0,
                ExcMessage("The statistics entry '" + name +
                           "' is declared twice."));
    AssertThrow(!name.empty() &&
                  name.find_first_of(" \t\n") == std::string::npos,
                ExcMessage("A statistics entry name must be one word, not '" +
                           name + "'."));
    by_name[name] = declared.size();
    declared.push_back({name, unit, documentation});
  }


  void
  Statistics::set(const std::string &name, const double value)
  {
    Entry &entry = declared[index(name)];
    entry.value  = value;
    entry.is_set = true;
  }


  double
  Statistics::operator[](const std::string &name) const
  {
    const Entry &entry = declared[index(name)];
    AssertThrow(entry.is_set,
                ExcMessage("The statistics entry '" + name +
                           "' has no value in this row."));
    return entry.value;
  }


  void
  Statistics::clear()
  {
    for (Entry &entry : declared)
      entry.is_set = false;
  }


  bool
  Statistics::complete() const
  {
    for (const Entry &entry : declared)
      if (!entry.is_set)
        return false;
    return true;
  }


  const std::vector<Statistics::Entry> &
  Statistics::entries() const
  {
    return declared;
  }


  unsigned int
  Statistics::index(const std::string &name) const
  {
    const auto it = by_name.find(name);
    AssertThrow(it != by_name.end(),
                ExcMessage("There is no statistics entry '" + name + "'."));
    return it->second;
  }
} // namespace gmpm
