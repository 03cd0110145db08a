// An elastic box (0.5 m x 0.5 m, E = 1 MPa, nu = 0.3, rho = 1000 kg/m^3,
// 20 x 20 cells of 0.025 m, 2 x 2 points per cell) placed on the floor and
// released at rest under gravity g = 9.81 m/s^2 must stay on the floor and
// oscillate about its static state. With a frictionless floor the box is in
// uniaxial stress (plane strain, E' = E / (1 - nu^2)): its centre of mass
// sinks by d = rho g H^2 / (3 E') = 0.744 mm at rest, so it moves between 0
// and about -2 d, with mean -d. Checked, explicit (alpha = 0.25) and
// implicit (theta = 1/2, 10 dt_exp), over 1 s (16 periods of the first
// mode): the centre of mass never rises above its start by more than a
// small fraction of d (the explicit scheme used to jump by a quarter of a
// cell: 11 d in this scene), its time mean is -d within 12 % (explicit; the
// error falls linearly with alpha) or 2 % (implicit), it never falls below
// -2.5 d, the energy k + s never exceeds the work of gravity
// W = M g . (x_c - x_c(0)) by more than a small fraction of M g d, and
// every step has floor nodes in contact. (The stack of two boxes and the
// static state reached with damping: damping_01.)
// Then the box on a frictional incline (tan(alpha) = 0.3 < mu = 0.5,
// gravity tilted): released unstressed, it slips a little while its
// vertical oscillation unloads the floor, and must then stick: over the
// second half of the run its centre of mass moves along the slope by less
// than a fraction of the static elastic shear of the box,
// rho g sin(alpha) H^2 / (3 G) (the explicit box used to creep at a growing
// speed: 80 times that). Last, the explicit box with 'Explicit stress
// velocity = transferred' (Eq. (46) read literally) jumps: its centre of
// mass rises above its start by more than 5 d.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  constexpr int    dim = 2;
  constexpr double g = 9.81, rho = 1000, E = 1e6, nu = 0.3, H = 0.5;

  struct Run
  {
    double       min_dy = 0, max_dy = 0, mean_dy = 0, max_energy_excess = 0;
    double       late_dx               = 0;
    unsigned int steps_without_contact = 0, n_steps = 0;
  };


  Run
  run(const std::string &name,
      const std::string &integrator,
      const double       tan_alpha,
      const double       mu,
      const std::string &extra = "")
  {
    write_resting_box(name, integrator, tan_alpha, mu, false, extra);
    gmpm::parameters::RunParameters<dim> prm;
    prm.read(name + ".prm");
    gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
    simulator.initialize();
    const auto start =
      gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
    const double g_norm = prm.time.gravity.norm();
    const double end    = prm.time.end_time;
    Run          r;
    double       time = 0, integral = 0, x_half = 0;
    while (simulator.advance())
      {
        const auto m =
          gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
        const double dy  = m.centre_of_mass[1] - start.centre_of_mass[1];
        const double now = simulator.current_time();
        integral += dy * (now - time);
        time     = now;
        r.min_dy = std::min(r.min_dy, dy);
        r.max_dy = std::max(r.max_dy, dy);
        if (now <= end / 2)
          x_half = m.centre_of_mass[0];
        // k + s less the work of gravity so far, in units of M g.
        const double work =
          prm.time.gravity * (m.centre_of_mass - start.centre_of_mass) / g_norm;
        r.max_energy_excess =
          std::max(r.max_energy_excess,
                   simulator.energy_balance().total() / (m.mass * g_norm) -
                     work);
      }
    r.mean_dy = integral / time;
    r.late_dx =
      std::abs(gmpm::measure_grain_motion(simulator.material_points(), 1)[0]
                 .centre_of_mass[0] -
               x_half);
    const StatisticsTable statistics(name + "/statistics.csv");
    for (unsigned int i = 1; i < statistics.size(); ++i)
      r.steps_without_contact += statistics.at(i, "wall_nodes") == 0;
    r.n_steps = statistics.size() - 1;
    return r;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit   log(argc, argv);
  const double E_prime = E / (1 - nu * nu);
  const double d       = rho * g * H * H / (3 * E_prime);
  const double G       = E / (2 * (1 + nu));
  deallog << "static sag of the centre of mass d = " << d << " m" << std::endl;
  for (const std::string integrator : {"explicit", "implicit"})
    {
      const Run r = run("resting_box_01_" + integrator, integrator, 0, 0);
      deallog << integrator << ", frictionless floor:" << std::endl;
      deallog << "  rows read: " << check(r.n_steps > 100) << std::endl;
      const double rise_bound = integrator == "explicit" ? 0.3 : 0.01;
      deallog << "  highest rise / d = " << r.max_dy / d << ", below "
              << rise_bound << ": " << check(r.max_dy < rise_bound * d)
              << std::endl;
      const double mean_tolerance = integrator == "explicit" ? 0.12 : 0.02;
      deallog << "  mean displacement / d = " << r.mean_dy / d << ", within "
              << mean_tolerance << " of -1: "
              << check(std::abs(r.mean_dy / d + 1) < mean_tolerance)
              << std::endl;
      deallog << "  lowest / d = " << r.min_dy / d
              << ", above -2.5: " << check(r.min_dy > -2.5 * d) << std::endl;
      const double excess_bound = integrator == "explicit" ? 0.3 : 0.01;
      deallog << "  max (k + s - W) / (M g d) = " << r.max_energy_excess / d
              << ", below " << excess_bound << ": "
              << check(r.max_energy_excess < excess_bound * d) << std::endl;
      deallog << "  steps without floor contact: " << r.steps_without_contact
              << std::endl;

      const double tan_alpha = 0.3;
      const Run    s         = run("resting_box_01_" + integrator + "_incline",
                        integrator,
                        tan_alpha,
                        0.5);
      const double shear =
        rho * g * std::sin(std::atan(tan_alpha)) * H * H / (3 * G);
      deallog << integrator
              << ", incline tan(alpha) = 0.3, mu = 0.5:" << std::endl;
      deallog << "  rows read: " << check(s.n_steps > 100) << std::endl;
      const double creep_bound = integrator == "explicit" ? 1.5 : 0.5;
      deallog << "  slope displacement over the second half / static shear = "
              << s.late_dx / shear << ", below " << creep_bound << ": "
              << check(s.late_dx < creep_bound * shear) << std::endl;
      deallog << "  steps without floor contact: " << s.steps_without_contact
              << std::endl;
    }

  // The stress velocity of Eq. (46) read literally lets the box jump.
  const Run r = run("resting_box_01_transferred",
                    "explicit",
                    0,
                    0,
                    "  set Explicit stress velocity = transferred");
  deallog << "explicit, stress velocity 'transferred': highest rise / d = "
          << r.max_dy / d << ", above 5: " << check(r.max_dy > 5 * d)
          << std::endl;
}
