#ifndef gmpm_contact_contact_ledger_h
#define gmpm_contact_contact_ledger_h

#include <algorithm>
#include <vector>

namespace gmpm
{
  /**
   * What the contact corrections of one step did (this rank's share): the
   * number of corrected grid nodes and the work of the normal and of the
   * frictional part of the correction, evaluated with the corrected
   * velocities, Eqs. (79) and (81)-(82) (J; J/m in 2D).
   */
  struct ContactLedger
  {
    unsigned int n_contact_nodes = 0;
    double       normal_work     = 0;
    double       friction_work   = 0;
    /** Work of the bond correction (holding bonded grains together). */
    double bond_work = 0;
    /**
     * The momentum the corrections gave each grain (N s; N s/m in 2D),
     * component d of grain g at g * dim + d; for a driven grain, minus the
     * momentum it gave the grains it pushes, the reaction a load cell on
     * the driver measures. Entries beyond its size are zero.
     */
    std::vector<double> impulse;

    /** Add @p value to entry @p index of the impulse. */
    void
    add_impulse(const unsigned int index, const double value)
    {
      if (impulse.size() <= index)
        impulse.resize(index + 1, 0.);
      impulse[index] += value;
    }

    ContactLedger &
    operator+=(const ContactLedger &other)
    {
      n_contact_nodes += other.n_contact_nodes;
      add_work(other);
      return *this;
    }

    /** Add the work and the impulse of @p other, not its node count. */
    void
    add_work(const ContactLedger &other)
    {
      normal_work += other.normal_work;
      friction_work += other.friction_work;
      bond_work += other.bond_work;
      if (impulse.size() < other.impulse.size())
        impulse.resize(other.impulse.size(), 0.);
      std::transform(other.impulse.begin(),
                     other.impulse.end(),
                     impulse.begin(),
                     impulse.begin(),
                     [](const double a, const double b) { return a + b; });
    }

    /** Scale the work and the impulse by @p factor. */
    void
    scale(const double factor)
    {
      normal_work *= factor;
      friction_work *= factor;
      bond_work *= factor;
      for (double &i : impulse)
        i *= factor;
    }
  };
} // namespace gmpm

#endif
