// A driven grain under the implicit theta-scheme is a rigid body that
// moves with its prescribed velocity: a piston (Prescribed velocity
// 0; -0.2 min(t / tau, 1) m/s, tau = 2 ms) pushed into an elastic box on
// the floor, at a fixed dt = 5 ms (the piston is started within the first
// step), 10 steps, theta = 1/2, 0.6 and 1:
//
// - at the end of every step the piston's velocity (grain statistics,
//   sum_p m_p v_p / M) is v(t^n+1) to 1e-12 m/s. Eq. (41) alone,
//   v^1 = (v^theta - (1 - theta) v^0) / theta with the prescribed v^theta,
//   made it alternate between 0 and -0.4 m/s at theta = 1/2 for good, and
//   the total energy with it;
// - its centre of mass moves by dt v(t^n + theta dt) in every step, the
//   velocity the contact with the box saw, to 1e-12 of the piston's
//   thickness;
// - the energy ledger of Eq. (85) closes: |energy_balance| < 5e-3 in
//   every step (measured 4.4e-3, 3.7e-3, 3.4e-3 at theta = 1/2, 0.6, 1:
//   the piston's impact on the box). The piston's kinetic energy change is
//   its driver's work (driven_grain_work) and has no theta term; booked
//   as theta dissipation too, it left 6.8e-2 and 4.8e-1 unaccounted at
//   theta = 0.6 and 1;
// - every step converges.
// Measured: velocity error 0, displacement error 1.3e-18 m (the piston's
// points all carry the same velocity); the old extrapolation missed v(t)
// by 0.2 m/s at theta = 1/2.

#include <cmath>

#include "run_scene.h"
#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  const double tau = 2e-3, thickness = 0.05;

  double
  piston_velocity(const double t)
  {
    return -0.2 * std::min(t / tau, 1.);
  }


  void
  run(const std::string &theta)
  {
    const std::string name = "driven_grain_01_" + theta;
    write_file(name + ".prm",
               piston_on_box_scene("2e-3") + R"(
subsection Time integration
  set Integrator        = implicit
  set End time          = 0.05
  set Time step control = fixed
  set Time step         = 5e-3
end
subsection Implicit solver
  set Theta                   = )" +
                 theta + R"(
  set Characteristic velocity = 0.2
end
)" + output_section(name, "  set Write grain statistics = true\n"));
    run_to_end(name + ".prm");
    const StatisticsTable statistics(name + "/statistics.csv");
    const StatisticsTable grains(name + "/grain_statistics.csv");
    const double          th             = std::stod(theta);
    double                velocity_error = 0, displacement_error = 0;
    unsigned int          rows   = 0;
    double                last_y = 0, last_t = 0;
    for (unsigned int r = 0; r < grains.size(); ++r)
      if (grains.at(r, "grain") == 2)
        {
          const double t = grains.at(r, "time");
          const double y = grains.at(r, "center_of_mass_y");
          velocity_error =
            std::max(velocity_error,
                     std::abs(grains.at(r, "velocity_y") - piston_velocity(t)));
          if (rows > 0)
            displacement_error =
              std::max(displacement_error,
                       std::abs(y - last_y -
                                (t - last_t) *
                                  piston_velocity(last_t + th * (t - last_t))));
          last_y = y;
          last_t = t;
          ++rows;
        }
    deallog << "theta = " << theta << ": " << rows - 1 << " steps" << std::endl;
    deallog << "  piston velocity v(t^n+1) to 1e-12 m/s: "
            << check(rows == 11 && velocity_error < 1e-12) << std::endl;
    deallog << "  piston displacement dt v(t^n + theta dt) to 1e-12 x its "
               "thickness: "
            << check(rows == 11 && displacement_error < 1e-12 * thickness)
            << std::endl;
    double max_balance = 0;
    for (unsigned int r = 1; r < statistics.size(); ++r)
      max_balance =
        std::max(max_balance, std::abs(statistics.at(r, "energy_balance")));
    deallog << "  |energy_balance| < 5e-3 in every step: "
            << check(statistics.size() == 11 && max_balance < 5e-3)
            << std::endl;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cerr << "theta = " << theta << ": velocity error " << velocity_error
                << " m/s, displacement error " << displacement_error
                << " m, max |energy_balance| " << max_balance << std::endl;
    deallog << "  every step converged: "
            << check(all_steps_converged(statistics, 1e-6)) << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  for (const std::string theta : {"0.5", "0.6", "1"})
    run(theta);
}
