// Boundary/<side> = clamped: a no-slip support. An elastic beam (1 m x
// 0.1 m, E = 100 MPa, nu = 0.3, rho = 1000 kg/m^3, cells of 0.025 m, 2 x 2
// points per cell) whose left end touches the left side, under gravity
// -9.81 m/s^2, no floor. With the left side clamped the beam hangs as a
// cantilever; with viscous damping near critical for its first bending
// mode (c = 70 1/s) it comes to rest in 0.3 s: the points next to the side
// (a quarter cell from it) move only by the bending strain there, less
// than 1.5 eps_max h / 4 with eps_max = (q L^2 / 2) (t / 2) / (E' I) the
// largest strain of the support section, and the centre of
// mass sinks by the mean deflection of an Euler-Bernoulli cantilever under
// its weight, q L^4 / (20 E' I) with E' = E / (1 - nu^2), within 10 %
// (the measured ratio is printed: shear deformation adds, the Q1 grid
// stiffens). With a plain wall instead, the undamped beam falls freely:
// after 0.1 s its centre-of-mass velocity is -g t to 1e-9 relative and its
// centre of mass has dropped by g t^2 / 2 within the leapfrog's dt / t.

#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <map>

#include "scenes.h"
#include "tests.h"

namespace
{
  constexpr int dim = 2;

  std::string
  scene(const std::string &name, const bool clamped)
  {
    return R"(
subsection Geometry
  set Upper corner = 1.5, 0.5
  set Number of cells = 60, 20
end
)" + elastic_material("beam", "1e8") +
           R"(
subsection Grains
  set Points per cell = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0, 0.35
    set Upper corner = 1, 0.45
    set Material = beam
  end
end
subsection Time integration
  set Gravity = 0, -9.81
)" +
           std::string(clamped ? R"(
  set End time = 0.3
  set Damping = viscous
  set Damping coefficient = 70)" :
                                 R"(
  set End time = 0.1)") +
           R"(
end
subsection Boundary
  set Left = )" +
           (clamped ? "clamped" : "wall") + R"(
  set Bottom = open
end
)" + output_section(name, "  set Statistics interval = 100\n");
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit       log(argc, argv);
  constexpr double g = 9.81, rho = 1000, E = 1e8, nu = 0.3, L = 1, t = 0.1;
  const double     E_prime = E / (1 - nu * nu);
  // Mean deflection of a cantilever under a uniform load q = rho g t:
  // w(x) = q x^2 (6 L^2 - 4 L x + x^2) / (24 E' I), mean q L^4 / (20 E' I).
  const double mean_deflection =
    rho * g * t * std::pow(L, 4) / (20 * E_prime * std::pow(t, 3) / 12);
  for (const bool clamped : {true, false})
    {
      const std::string name =
        std::string("clamped_01_") + (clamped ? "clamped" : "wall");
      write_file(name + ".prm", scene(name, clamped));
      gmpm::parameters::RunParameters<dim> prm;
      prm.read(name + ".prm");
      gmpm::Simulator<dim> simulator(prm, MPI_COMM_WORLD);
      simulator.initialize();
      const double h = prm.geometry.cell_size()[0];
      std::map<types::particle_index, Point<dim>> start;
      for (const auto &p : simulator.material_points().handler())
        if (p.get_location()[0] < h / 2)
          start[p.get_id()] = p.get_location();
      const auto m0 =
        gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
      double dt = 0;
      while (simulator.advance())
        if (dt == 0)
          dt = simulator.current_time();
      const double time     = simulator.current_time();
      double       max_move = 0;
      unsigned int n_found  = 0;
      for (const auto &p : simulator.material_points().handler())
        if (start.count(p.get_id()))
          {
            max_move =
              std::max(max_move, p.get_location().distance(start[p.get_id()]));
            ++n_found;
          }
      max_move = Utilities::MPI::max(max_move, MPI_COMM_WORLD);
      n_found  = Utilities::MPI::sum(n_found, MPI_COMM_WORLD);
      const auto m1 =
        gmpm::measure_grain_motion(simulator.material_points(), 1)[0];
      const double drop = m0.centre_of_mass[1] - m1.centre_of_mass[1];
      deallog << (clamped ? "clamped" : "wall") << ":" << std::endl;
      if (clamped)
        {
          deallog << "  points next to the left side: " << n_found << std::endl;
          const double eps_max =
            rho * g * t * L * L / 2 * (t / 2) / (E_prime * std::pow(t, 3) / 12);
          deallog << "  their largest move / (eps_max h / 4) = "
                  << max_move / (eps_max * h / 4) << ", below 1.5: "
                  << check(n_found > 0 && max_move < 1.5 * eps_max * h / 4)
                  << std::endl;
          deallog << "  drop / Euler-Bernoulli mean deflection = "
                  << drop / mean_deflection << ", within 10 % of 1: "
                  << check(std::abs(drop / mean_deflection - 1) < 0.1)
                  << std::endl;
        }
      else
        {
          const double v = m1.velocity()[1];
          deallog << "  velocity / (-g t) = 1 to 1e-9: "
                  << check(std::abs(v / (-g * time) - 1) < 1e-9) << std::endl;
          deallog << "  drop / (g t^2 / 2) - 1 within dt / t: "
                  << check(std::abs(drop / (0.5 * g * time * time) - 1) <
                           dt / time)
                  << std::endl;
        }
    }
}
