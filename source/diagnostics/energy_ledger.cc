#include <gmpm/diagnostics/energy_ledger.h>

#include <deal.II/base/mpi.h>

#include <vector>

namespace gmpm
{
  using namespace dealii;

  void
  EnergyLedger::add(const EnergyLedger &other)
  {
    for (const auto term : Totals::terms)
      local.*term += other.local.*term;
  }


  void
  EnergyLedger::add(const StepReport &report)
  {
    local.normal_work +=
      report.grain_contact.normal_work + report.walls.normal_work;
    local.friction_dissipation -=
      report.grain_contact.friction_work + report.walls.friction_work;
    local.bond_work += report.grain_contact.bond_work + report.walls.bond_work;
    local.theta_dissipation += report.theta_dissipation;
    local.lumped_mass_dissipation += report.lumped_mass_dissipation;
    local.plastic_dissipation += report.plastic_dissipation;
    local.damping_dissipation += report.damping_dissipation;
    local.gravity_work += report.gravity_work;
    local.driven_grain_work += report.driven_grain_work;
    local.leapfrog_dissipation += report.leapfrog_dissipation;
  }


  EnergyLedger::Totals
  EnergyLedger::totals(const MPI_Comm communicator) const
  {
    // One reduction for all terms.
    std::vector<double> values;
    for (const auto term : Totals::terms)
      values.push_back(local.*term);
    Utilities::MPI::sum(values, communicator, values);
    Totals totals;
    for (unsigned int i = 0; i < values.size(); ++i)
      totals.*Totals::terms[i] = values[i];
    return totals;
  }


  double
  EnergyLedger::Totals::dissipated() const
  {
    return theta_dissipation + lumped_mass_dissipation + friction_dissipation +
           plastic_dissipation + damping_dissipation + leapfrog_dissipation;
  }

} // namespace gmpm
