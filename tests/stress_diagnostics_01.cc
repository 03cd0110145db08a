// Stress diagnostics of material points (Sections 8.4-8.5):
// - for sigma = [[a, t], [t, b]] with sigma_zz tracked by the plastic model,
//   the in-plane principal stresses are (a + b)/2 +- sqrt(((a - b)/2)^2 +
//   t^2) (in 3D those of the x-y plane), the von Mises stress is sqrt(3/2) |dev
//   sigma| of the 3D stress; the elastic model's sigma_zz is lambda tr(e);
// - the fringe value (126) is cos(2 pi f_no d / d_max): 1 at d = 0 and at
//   d = d_max / f_no, -1 at half that;
// - the volume-weighted histogram (Fig. 15): its area fractions sum to 1,
//   the mean, maximum and fraction above the threshold are exact, values
//   past the last bin land in the overflow line, and two frames
//   accumulate to the frame-count-weighted result; the written CSV table
//   (header lower_Pa,upper_Pa,area_fraction) reads back the same
//   fractions, and its summary file the same mean.
//@ label debug

#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/materials/linear_elastic.h>
#include <gmpm/materials/von_mises_plasticity.h>
#include <gmpm/particles/point_properties.h>

#include <fstream>
#include <sstream>

#include "tests.h"

int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  using PP = gmpm::PointProperties<2>;

  // A plastic point: sigma_xx = 300, sigma_yy = -100, sigma_xy = 150,
  // sigma_zz = 50 MPa, eps_p = 0.02.
  const gmpm::VonMisesPlasticity<2> plastic(10e9, 5e9, 1000., 3e8, 0., 0.);
  std::vector<double>               q(PP::n_properties(2), 0.);
  q[PP::stress + 0] = 300e6;
  q[PP::stress + 1] = -100e6;
  q[PP::stress + 2] = 150e6;
  q[PP::state + 0]  = 0.02;
  q[PP::state + 1]  = 50e6;
  const gmpm::PointStress p =
    gmpm::point_stress<2>(make_array_view(q), plastic);
  const double          radius = std::sqrt(200e6 * 200e6 + 150e6 * 150e6);
  SymmetricTensor<2, 3> full;
  full[0][0] = 300e6;
  full[1][1] = -100e6;
  full[0][1] = 150e6;
  full[2][2] = 50e6;
  deallog << "principal stresses (a+b)/2 +- r, difference 2 r = "
          << 2 * radius / 1e6 << " MPa: "
          << check(std::abs(p.sigma_1 - (100e6 + radius)) < 1e-6 &&
                   std::abs(p.sigma_2 - (100e6 - radius)) < 1e-6 &&
                   std::abs(p.difference - 2 * radius) < 1e-6)
          << std::endl;
  // In 3D the difference is that of the x-y plane, whatever sigma_zz,
  // sigma_xz and sigma_yz are.
  SymmetricTensor<2, 3> stress_3d = full;
  stress_3d[0][2]                 = 70e6;
  stress_3d[1][2]                 = -40e6;
  deallog << "in-plane difference in 3D = 2 r: "
          << check(std::abs(gmpm::in_plane_stress_difference(stress_3d) -
                            2 * radius) < 1e-6)
          << std::endl;
  deallog << "von Mises sqrt(3/2)|dev sigma| with sigma_zz: "
          << check(std::abs(p.von_mises -
                            std::sqrt(1.5) * deviator(full).norm()) < 1e-6)
          << ", eps_p: " << check(p.plastic_strain == 0.02) << std::endl;

  // An elastic point in plane strain: sigma_zz = lambda tr(e).
  const gmpm::LinearElastic<2> elastic(10e9, 6e9, 1000.);
  std::vector<double>          e(PP::n_properties(0), 0.);
  e[PP::strain + 0] = 1e-3;
  e[PP::strain + 1] = -2e-3;
  const SymmetricTensor<2, 3> ez =
    elastic.full_stress(PP::get_tensor(e.data(), PP::strain),
                        SymmetricTensor<2, 2>(),
                        {});
  deallog << "elastic sigma_zz = lambda tr(e): "
          << check(std::abs(ez[2][2] - (10e9 - 4e9) * (-1e-3)) < 1e-6)
          << std::endl;

  deallog << "fringe: 1 at 0 and d_max / f_no, -1 at d_max / (2 f_no): "
          << check(std::abs(gmpm::fringe_value(0, 8, 4) - 1) < 1e-15 &&
                   std::abs(gmpm::fringe_value(2, 8, 4) - 1) < 1e-12 &&
                   std::abs(gmpm::fringe_value(1, 8, 4) + 1) < 1e-12)
          << std::endl;

  // Histogram: 10 bins of 10 MPa, threshold 30 MPa.
  gmpm::StressHistogram h(10, 100e6, 30e6);
  const bool rank0 = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (rank0)
    {
      h.add(5e6, 1.);   // bin 0
      h.add(35e6, 2.);  // bin 3
      h.add(99e6, 1.);  // bin 9
      h.add(250e6, 4.); // overflow
    }
  h.sum_over(MPI_COMM_WORLD);
  const double mean = (5e6 + 70e6 + 99e6 + 1000e6) / 8;
  deallog << "mean, maximum, fraction above 30 MPa exact: "
          << check(std::abs(h.mean() - mean) < 1e-6 && h.maximum() == 250e6 &&
                   std::abs(h.fraction_above_threshold() - 7. / 8.) < 1e-15)
          << std::endl;
  gmpm::StressHistogram accumulated = h;
  gmpm::StressHistogram second(10, 100e6, 30e6);
  if (rank0)
    second.add(15e6, 8.); // bin 1
  second.sum_over(MPI_COMM_WORLD);
  accumulated.add(second);
  deallog << "two frames: mean " << accumulated.mean() / 1e6
          << " MPa = (8 mean_1 + 8 * 15 MPa) / 16: "
          << check(std::abs(accumulated.mean() - (8 * mean + 120e6) / 16) <
                     1e-6 &&
                   accumulated.n_frames() == 2)
          << std::endl;

  accumulated.write("histogram.csv", "test", MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  std::ifstream       in("histogram.csv");
  std::string         line;
  std::vector<double> fraction;
  std::getline(in, line);
  deallog << "CSV header: " << line << std::endl;
  while (std::getline(in, line))
    if (!line.empty())
      fraction.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  std::ifstream summary("histogram_summary.txt");
  std::string   mean_entry;
  while (std::getline(summary, line))
    if (line.rfind("mean_Pa = ", 0) == 0)
      mean_entry = line.substr(10);
  deallog << "summary mean_Pa = " << mean_entry << ", the mean: "
          << check(!mean_entry.empty() &&
                   std::abs(std::stod(mean_entry) - accumulated.mean()) <
                     1e-7 * accumulated.mean())
          << std::endl;
  double sum = 0;
  for (const double f : fraction)
    sum += f;
  deallog << "table: 10 bins + overflow, fractions sum to 1: "
          << check(fraction.size() == 11 && std::abs(sum - 1) < 1e-12)
          << ", bins 0, 1, 3, 9, overflow = 1, 8, 2, 1, 4 of 16: "
          << check(fraction.size() == 11 &&
                   std::abs(fraction[0] - 1. / 16) < 1e-12 &&
                   std::abs(fraction[1] - 8. / 16) < 1e-12 &&
                   std::abs(fraction[3] - 2. / 16) < 1e-12 &&
                   std::abs(fraction[9] - 1. / 16) < 1e-12 &&
                   std::abs(fraction[10] - 4. / 16) < 1e-12)
          << std::endl;
}
