#ifndef gmpm_diagnostics_energy_ledger_h
#define gmpm_diagnostics_energy_ledger_h

#include <gmpm/contact/contact_ledger.h>
#include <gmpm/integrators/time_integrator.h>

#include <mpi.h>
#include <string>

namespace gmpm
{
  /**
   * The terms of the energy balance of Eq. (85) summed over the steps of a
   * run (this rank's shares): the work of the normal, bond and external
   * actions and each dissipation, so that E + dissipated() - W = E^0, W
   * the normal, bond, gravity and driver work, when they account for every
   * change of E = k + s.
   */
  class EnergyLedger
  {
  public:
    /** Add the terms of one step. */
    void
    add(const StepReport &report);

    /** Add the sums of @p other (another rank's, resuming a checkpoint on
     *  fewer ranks). */
    void
    add(const EnergyLedger &other);

    /** The sums over all ranks (collective), in J (J/m in 2D). */
    struct Totals
    {
      /** Work of the normal contact and wall corrections, Eq. (79). */
      double normal_work = 0;
      /** Minus the friction work of Eq. (82), >= 0. */
      double friction_dissipation = 0;
      /** Work of the corrections holding bonded grains together. */
      double bond_work = 0;
      /** The theta - 1/2 term of Eq. (85), >= 0. */
      double theta_dissipation = 0;
      /** Minus the lumped-mass decrement of Eq. (84), >= 0. */
      double lumped_mass_dissipation = 0;
      /** Minus the plastic work of Eq. (83), >= 0. */
      double plastic_dissipation = 0;
      /** Work removed by the artificial damping, >= 0. */
      double damping_dissipation = 0;
      /** Work of gravity on the grains that are not driven. */
      double gravity_work = 0;
      /** Work of the drivers on the driven grains. */
      double driven_grain_work = 0;
      /** Energy lost by the explicit scheme's staggered update. */
      double leapfrog_dissipation = 0;

      /** Every dissipation term together. */
      double
      dissipated() const;

      /** The work terms together: normal, bond, gravity and driver work. */
      double
      work() const;

      /** Every term above. */
      static constexpr double Totals::*terms[] = {
        &Totals::normal_work,
        &Totals::friction_dissipation,
        &Totals::bond_work,
        &Totals::theta_dissipation,
        &Totals::lumped_mass_dissipation,
        &Totals::plastic_dissipation,
        &Totals::damping_dissipation,
        &Totals::gravity_work,
        &Totals::driven_grain_work,
        &Totals::leapfrog_dissipation};

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        for (const auto term : terms)
          archive &this->*term;
      }
    };

    Totals
    totals(const MPI_Comm communicator) const;

    /**
     * The end-of-run account of the energy change: E - E^0 in units of
     * @p energy_scale (E_s), and each ledger term's share of it (work
     * added, dissipation subtracted), largest first, terms below 1e-6 E_s
     * left out, and the part no term accounts for (the energy_balance
     * statistic). One line per term.
     */
    static std::string
    describe_energy_change(const Totals &totals,
                           const double  initial_energy,
                           const double  final_energy,
                           const double  energy_scale);

    /** This rank's sums (checkpoints). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &local;
    }

  private:
    /** This rank's sums. */
    Totals local;
  };
} // namespace gmpm

#endif
