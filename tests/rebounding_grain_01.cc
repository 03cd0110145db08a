// The rebounding grain of Section 8.1 (Table II), explicit, CFL 0.25, to
// 0.6 us: one wall impact. Every 100th statistics row in scaled units, so
// that numdiff compares every column at 8 significant digits: t in us, dt
// in ns, energies and the ledger in units of E^0, momentum in units of
// the initial p_x. Checks: the grain bounces back (p_x changes sign); the
// energy ledger closes to 1e-6 E^0 in every row (measured 2e-13); dt never
// exceeds the CFL step 0.25 dx / c (Eq. (122)) and equals it in free
// flight, before the impact (the first 300 steps). The explicit energy
// grows at the impact (E/E0 = 1.80 at the end), as the paper's explicit
// runs do (benchmarks/README.md: 2.4x over four impacts).
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  write_rebounding_grain("rebounding_grain_01.prm",
                         "rebounding_grain_01",
                         "  set End time = 6e-7\n");
  gmpm::parameters::RunParameters<2> prm;
  prm.read("rebounding_grain_01.prm");
  gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
  simulator.run();

  const StatisticsTable statistics("rebounding_grain_01/statistics.csv");
  const double          E0 = statistics.at(0, "total_energy");
  const double          p0 = statistics.at(0, "momentum_x");
  const double          dx = 1.38006e-4 / 17;
  const double          dt_cfl =
    0.25 * dx / std::sqrt((11.36e9 + 4. / 3 * 7.48e9) / 1900);
  double max_balance = 0, max_dt_ratio = 0, free_flight_dt_error = 0;
  for (unsigned int r = 0; r < statistics.size(); ++r)
    {
      max_balance        = std::max(max_balance,
                             std::abs(statistics.at(r, "energy_balance")) / E0);
      const double ratio = statistics.at(r, "dt") / dt_cfl;
      max_dt_ratio       = std::max(max_dt_ratio, ratio);
      if (r > 0 && r <= 300)
        free_flight_dt_error =
          std::max(free_flight_dt_error, std::abs(ratio - 1));
    }
  deallog << "step t[us] dt[ns] k/E0 s/E0 E/E0 p_x/p0 p_y/p0 wall_nodes "
             "lumped_mass/E0 leapfrog/E0 balance/E0"
          << std::endl;
  deallog << std::setprecision(8);
  for (unsigned int r = 0; r < statistics.size(); ++r)
    if (r % 100 == 0 || r + 1 == statistics.size())
      deallog << statistics.at(r, "step") << ' '
              << statistics.at(r, "time") * 1e6 << ' '
              << statistics.at(r, "dt") * 1e9 << ' '
              << statistics.at(r, "particle_kinetic_energy") / E0 << ' '
              << statistics.at(r, "strain_energy") / E0 << ' '
              << statistics.at(r, "total_energy") / E0 << ' '
              << statistics.at(r, "momentum_x") / p0 << ' '
              << statistics.at(r, "momentum_y") / p0 << ' '
              << statistics.at(r, "wall_nodes") << ' '
              << statistics.at(r, "lumped_mass_dissipation") / E0 << ' '
              << statistics.at(r, "leapfrog_dissipation") / E0 << ' '
              << statistics.at(r, "energy_balance") / E0 << std::endl;
  deallog << "rebounds (p_x changes sign): "
          << check(p0 < 0 && statistics.back("momentum_x") > 0) << std::endl;
  deallog << "ledger closes to 1e-6 E^0 in every row: "
          << check(max_balance < 1e-6) << std::endl;
  deallog << "dt <= 0.25 dx / c in every row: "
          << check(max_dt_ratio < 1 + 1e-12)
          << ", equal to 1e-12 in free flight: "
          << check(free_flight_dt_error < 1e-12) << std::endl;
}
