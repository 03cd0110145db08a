#ifndef gmpm_contact_contact_ledger_h
#define gmpm_contact_contact_ledger_h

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

    ContactLedger &
    operator+=(const ContactLedger &other)
    {
      n_contact_nodes += other.n_contact_nodes;
      add_work(other);
      return *this;
    }

    /** Add the work of @p other, not its node count. */
    void
    add_work(const ContactLedger &other)
    {
      normal_work += other.normal_work;
      friction_work += other.friction_work;
      bond_work += other.bond_work;
    }
  };
} // namespace gmpm

#endif
