// The rebounding grain of Section 8.3 (HMX, -100 m/s, impact stress
// rho c v = 0.64 GPa) made of von Mises grains with sigma_y = 300 MPa,
// to 1 us (one wall impact: the grain loses 81 % (implicit) or 92 %
// (explicit) of its energy to plastic work, within 0.05 E^0, and rebounds
// slowly), implicit (theta = 1/2, 2.5 dt_exp,
// weighted Jacobi) and explicit (CFL 0.25). In both: the grain yields (plastic
// dissipation > 0), the plastic dissipation of Eq. (83) never decreases
// from one statistics row to the next, and no point's in-plane principal
// stress difference exceeds 2/sqrt(3) sigma_y = 346.4 MPa (1 + 1e-9).
// The grain rebounds (momentum_x changes sign). Implicit: every step
// converges, and the energy ledger (85) with the plastic term closes in
// every row, |E + dissipated - E^0| / E^0 < 5e-3 (measured 2.6e-3 during
// the impact, 5.7e-4 at the end); without the plastic term it would miss
// by the plastic dissipation, 0.81 E^0.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  void
  run(const std::string &integrator)
  {
    constexpr int     dim       = 2;
    const std::string name      = "plasticity_03_" + integrator;
    const std::string von_mises = "set Model = elastic plastic\n"
                                  "set Yield stress = 300e6\n";
    if (integrator == "implicit")
      write_implicit_rebounding_grain(
        name + ".prm", name, "set End time = 1e-6", "", von_mises);
    else
      write_rebounding_grain(
        name + ".prm", name, "set End time = 1e-6", "", von_mises);
    gmpm::parameters::RunParameters<dim> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
    simulator.run();

    const StatisticsTable statistics(name + "/statistics.csv");
    const double          bound    = 2. / std::sqrt(3.) * 300e6;
    bool                  monotone = true, bounded = true;
    double                max_balance = 0;
    for (unsigned int r = 0; r < statistics.size(); ++r)
      {
        max_balance =
          std::max(max_balance, std::abs(statistics.at(r, "energy_balance")));
        bounded = bounded && statistics.at(r, "max_stress_difference") <=
                               bound * (1 + 1e-9);
        if (r > 0)
          monotone = monotone && statistics.at(r, "plastic_dissipation") >=
                                   statistics.at(r - 1, "plastic_dissipation");
      }
    const double plastic = statistics.back("plastic_dissipation");
    const double E0      = statistics.at(0, "total_energy");
    deallog << integrator << ": wall impact, rebound: "
            << check(wall_impacts(statistics) >= 1 &&
                     statistics.at(0, "momentum_x") < 0 &&
                     statistics.back("momentum_x") > 0)
            << std::endl;
    // Measured 0.814 (implicit) and 0.921 (explicit): within 0.05 E^0.
    const double expected = (integrator == "implicit") ? 0.814 : 0.921;
    deallog << integrator
            << ": plastic dissipation / E^0 = " << std::setprecision(3)
            << plastic / E0 << ", within 0.05 of " << expected << ": "
            << check(std::abs(plastic / E0 - expected) < 0.05)
            << ", never decreases: " << check(monotone) << std::endl;
    deallog << integrator
            << ": sigma_1 - sigma_2 <= 2/sqrt(3) sigma_y: " << check(bounded)
            << std::endl;
    if (integrator == "implicit")
      {
        deallog << "implicit: every step converged: "
                << check(all_steps_converged(statistics, 1e-6)) << std::endl;
        deallog << "implicit: ledger with plastic work closes to 5e-3: "
                << check(max_balance < 5e-3)
                << ", plastic dissipation / E^0 larger than that: "
                << check(plastic / E0 > 5e-3) << std::endl;
      }
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  run("implicit");
  run("explicit");
}
