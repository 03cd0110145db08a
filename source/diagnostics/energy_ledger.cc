#include <gmpm/diagnostics/energy_ledger.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>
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


  double
  EnergyLedger::Totals::work() const
  {
    return normal_work + bond_work + gravity_work + driven_grain_work;
  }


  std::string
  EnergyLedger::describe_energy_change(const Totals &totals,
                                       const double  initial_energy,
                                       const double  final_energy,
                                       const double  energy_scale)
  {
    std::ostringstream out;
    out << std::setprecision(3) << std::showpos;
    if (energy_scale <= 0)
      return "Energy: no energy in the scene (E_s = 0).\n";
    const double change = (final_energy - initial_energy) / energy_scale;
    // Each term's contribution to E - E^0 of Eq. (85), in E_s.
    std::vector<std::pair<double, std::string>> shares = {
      {totals.normal_work, "work of the normal contact and wall corrections"},
      {totals.bond_work, "work of the bonds"},
      {totals.gravity_work, "work of gravity"},
      {totals.driven_grain_work, "work of the driven grains"},
      {-totals.friction_dissipation, "friction dissipation (82)"},
      {-totals.theta_dissipation,
       "theta - 1/2 dissipation of the implicit scheme (85)"},
      {-totals.lumped_mass_dissipation,
       "lumped-mass dissipation (84): velocities averaged from points to nodes"},
      {-totals.plastic_dissipation, "plastic dissipation (83)"},
      {-totals.damping_dissipation, "artificial damping"},
      {-totals.leapfrog_dissipation,
       "staggered update of the explicit scheme"}};
    for (auto &share : shares)
      share.first /= energy_scale;
    std::sort(shares.begin(), shares.end(), [](const auto &a, const auto &b) {
      return std::abs(a.first) > std::abs(b.first);
    });
    out << "Energy: (E - E0)/E_s = " << change
        << " at the end; the ledger of Eq. (85) attributes it to:\n";
    for (const auto &[share, name] : shares)
      if (std::abs(share) >= 1e-6)
        out << "  " << std::setw(10) << share << "  " << name << '\n';
    const double unaccounted =
      change - (totals.work() - totals.dissipated()) / energy_scale;
    out << "  " << std::setw(10) << unaccounted
        << "  not accounted for by any term (the energy_balance column: "
           "the error of the scheme that the ledger does not model)\n";
    return out.str();
  }

} // namespace gmpm
