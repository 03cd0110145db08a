// The end-of-run energy account (EnergyLedger::describe_energy_change): a
// run ends by saying what the ledger of Eq. (85) attributes E - E^0 to.
// With made-up ledger totals (work added, dissipation subtracted) and
// E^0 = 2, E = 1.5, E_s = 2 J:
// - (E - E^0)/E_s = -0.25;
// - the shares are the terms in units of E_s with the sign of their
//   effect on E, largest first: theta dissipation 0.4 J -> -0.2, normal
//   work 0.2 J -> +0.1, friction 0.1 J -> -0.05, gravity 0.02 J -> +0.01;
//   a term below 1e-6 E_s (bond work 1e-7 J) is left out;
// - the part no term accounts for is -0.25 - (0.22 + 1e-7 - 0.5)/2
//   = -0.11 (and the printed value is parsed back to check it);
// - a scene without energy (E_s = 0) says so instead of dividing by zero.
//@ label debug

#include <gmpm/diagnostics/energy_ledger.h>

#include <sstream>

#include "tests.h"

int
main()
{
  initlog();
  gmpm::EnergyLedger::Totals totals;
  totals.theta_dissipation    = 0.4;
  totals.normal_work          = 0.2;
  totals.friction_dissipation = 0.1;
  totals.gravity_work         = 0.02;
  totals.bond_work            = 1e-7;
  const std::string text =
    gmpm::EnergyLedger::describe_energy_change(totals, 2., 1.5, 2.);
  const auto log_lines = [](const std::string &lines) {
    std::istringstream in(lines);
    for (std::string line; std::getline(in, line);)
      deallog << line << std::endl;
  };
  log_lines(text);

  std::istringstream  lines(text);
  std::string         line;
  std::vector<double> shares;
  std::getline(lines, line);
  const bool change_stated =
    line.find("(E - E0)/E_s = -0.25 ") != std::string::npos;
  while (std::getline(lines, line))
    shares.push_back(std::stod(line));
  deallog << "change -0.25 stated: " << check(change_stated) << std::endl;
  deallog << "four shares, largest first, then the unaccounted part: "
          << check(shares.size() == 5 && shares[0] == -0.2 &&
                   shares[1] == 0.1 && shares[2] == -0.05 && shares[3] == 0.01)
          << std::endl;
  deallog << "unaccounted -0.11: "
          << check(shares.size() == 5 && std::abs(shares[4] + 0.11) < 1e-6)
          << std::endl;
  log_lines(gmpm::EnergyLedger::describe_energy_change(totals, 0., 0., 0.));
}
