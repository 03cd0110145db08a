// A material that no grain is made of costs nothing: it sets neither the
// explicit time step (122) nor the state the points carry.
// - max_wave_speed and n_state_variables over the grains' materials: with
//   HMX (K = 11.36 GPa, G = 7.48 GPa, rho = 1900 kg/m^3, elastic) and a
//   von Mises material 1000 times stiffer, grains of HMX alone give
//   c = sqrt((K + 4 G / 3) / rho) = 3351 m/s and no state; a grain of each
//   gives sqrt(1000) times that and the plastic model's 2 state variables.
// - The rebounding grain of Section 8.3 to 0.1 us with that stiff material
//   declared but unused runs exactly as without it: the same steps and
//   every statistics column equal in every row.
//@ label debug

#include <gmpm/materials/linear_elastic.h>
#include <gmpm/materials/von_mises_plasticity.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <fstream>
#include <sstream>

#include "scenes.h"
#include "statistics_table.h"
#include "tests.h"

namespace
{
  StatisticsTable
  run(const bool with_unused_material)
  {
    const std::string name = with_unused_material ? "declared" : "plain";
    write_rebounding_grain(name + ".prm", name, "set End time = 1e-7");
    if (with_unused_material)
      {
        std::ifstream      in(name + ".prm");
        std::ostringstream text;
        text << in.rdbuf();
        std::string       scene = text.str();
        const std::string start = "subsection Materials\n";
        const auto        at    = scene.find(start);
        AssertThrow(at != std::string::npos,
                    ExcMessage("the scene has no Materials subsection"));
        scene.insert(at + start.size(),
                     "  set Number of materials = 2\n"
                     "  subsection Material 2\n"
                     "    set Name = stiff\n"
                     "    set Model = elastic plastic\n"
                     "    set Density = 1900\n"
                     "    set Bulk modulus = 11.36e12\n"
                     "    set Shear modulus = 7.48e12\n"
                     "  end\n");
        write_file(name + ".prm", scene);
      }
    gmpm::parameters::RunParameters<2> prm;
    prm.read(name + ".prm");
    AssertThrow(prm.materials.materials.size() ==
                  (with_unused_material ? 2u : 1u),
                ExcMessage("the second material was not read"));
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.run();
    return StatisticsTable(name + "/statistics.csv");
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);

  std::vector<std::unique_ptr<gmpm::MaterialModel<2>>> materials;
  materials.push_back(
    std::make_unique<gmpm::LinearElastic<2>>(11.36e9, 7.48e9, 1900.));
  materials.push_back(std::make_unique<gmpm::VonMisesPlasticity<2>>(
    11.36e12, 7.48e12, 1900., 3e8, 0., 0.));
  const double c      = std::sqrt((11.36e9 + 4. / 3. * 7.48e9) / 1900.);
  const double c_hmx  = gmpm::max_wave_speed(materials, {0, 0});
  const double c_both = gmpm::max_wave_speed(materials, {0, 1});
  deallog << "HMX grains: c = " << c_hmx << " m/s (analytic " << c
          << "): " << check(std::abs(c_hmx / c - 1) < 1e-14)
          << ", state variables " << gmpm::n_state_variables(materials, {0, 0})
          << std::endl;
  deallog << "a grain of each: c / c_HMX = " << c_both / c_hmx << ": "
          << check(std::abs(c_both / c_hmx - std::sqrt(1000.)) < 1e-12)
          << ", state variables " << gmpm::n_state_variables(materials, {0, 1})
          << std::endl;

  const StatisticsTable plain    = run(false);
  const StatisticsTable declared = run(true);
  bool                  same     = plain.size() == declared.size() &&
              plain.column_names() == declared.column_names();
  for (const std::string &column : plain.column_names())
    same = same && plain.column(column) == declared.column(column);
  deallog << "rebounding grain with the stiff material declared, unused: "
          << declared.size() - 1 << " steps against " << plain.size() - 1
          << ", dt = " << declared.at(1, "dt")
          << " s, every column equal: " << check(same) << std::endl;
}
