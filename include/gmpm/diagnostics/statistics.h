#ifndef gmpm_diagnostics_statistics_h
#define gmpm_diagnostics_statistics_h

#include <map>
#include <string>
#include <vector>

namespace gmpm
{
  /**
   * The named quantities of one statistics row: each entry is declared
   * once, with its unit and documentation, in the order of the columns it
   * becomes, and takes a value per recorded row. Values are set by name;
   * a row is complete when every declared entry has been set since the
   * last clear().
   */
  class Statistics
  {
  public:
    struct Entry
    {
      std::string name;
      /** Unit, e.g. "J; J/m in 2D"; empty for counts and ratios. */
      std::string unit;
      std::string documentation;
      double      value  = 0;
      bool        is_set = false;
    };

    /** Add the entry @p name; it must not exist yet. */
    void
    declare(const std::string &name,
            const std::string &unit,
            const std::string &documentation);

    /** Set the value of the declared entry @p name for this row. */
    void
    set(const std::string &name, const double value);

    /** The value of the entry @p name set for this row. */
    double
    operator[](const std::string &name) const;

    /** Mark every value unset: the next row begins. */
    void
    clear();

    /** Whether every entry has a value for this row. */
    bool
    complete() const;

    /** The entries in column order. */
    const std::vector<Entry> &
    entries() const;

  private:
    unsigned int
    index(const std::string &name) const;

    std::vector<Entry>                  declared;
    std::map<std::string, unsigned int> by_name;
  };
} // namespace gmpm

#endif
