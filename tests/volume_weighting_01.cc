// The volume-weighted normal correction and its relaxation time (Contact/
// Volume weighting time, Eq. (55)): two elastic boxes approaching across a
// gap of half a cell, so that the nodes they share have volume fractions
// V_f below 1. The grain contact corrects the transferred momenta with
// volume weighting off (weight 1), on as the paper applies it (tau_V = 0,
// weight V_f) and with relaxation times tau_V at correction times s. The
// corrections are linear in the weight of a node (Eq. (11) removes the net
// correction in proportion to mass), so at every contact node and grain
// the measured weight is w = (dp . dp_1) / |dp_1|^2 with dp_1 the
// correction without volume weighting. Checked: the tau_V = 0 weights are
// V_f in (0, 1] and some are below 1; with tau_V > 0 they are
// V_f s / ((1 - V_f) tau_V + V_f s) to round-off, V_f itself at s = tau_V;
// every correction conserves momentum at the node to round-off.
//@ label debug

#include <gmpm/contact/grain_contact.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "step_scene.h"
#include "tests.h"

namespace
{
  constexpr int dim = 2;

  /** The correction of the transferred momenta, new_momentum() -
   *  momentum() of every grain, with the contact @p parameters but the
   *  relaxation time @p tau and correction time @p s (s). */
  std::vector<std::vector<double>>
  correction(StepScene<dim>           &scene,
             gmpm::parameters::Contact parameters,
             const double              tau,
             const double              s)
  {
    parameters.volume_weighting_time = tau;
    gmpm::GrainContact<dim> contact(scene.grid_nodes,
                                    parameters,
                                    scene.prm.grain_material,
                                    scene.prescribed,
                                    1.);
    for (auto &grain : scene.grains)
      {
        grain->new_momentum() = grain->momentum();
        grain->new_momentum().update_ghost_values();
      }
    contact.apply(scene.grains, s);
    std::vector<std::vector<double>> dp;
    for (auto &grain : scene.grains)
      {
        std::vector<double> d(grain->mass().locally_owned_size());
        for (unsigned int i = 0; i < d.size(); ++i)
          d[i] = grain->new_momentum().local_element(i) -
                 grain->momentum().local_element(i);
        dp.push_back(d);
      }
    return dp;
  }

  /** The weight of each corrected (grain, node) of @p dp against @p dp_1,
   *  where |dp_1| > 1e-12 times the largest |dp_1|. */
  std::vector<double>
  weights(const std::vector<std::vector<double>> &dp,
          const std::vector<std::vector<double>> &dp_1)
  {
    double largest = 0;
    for (const auto &d : dp_1)
      for (const double x : d)
        largest = std::max(largest, std::abs(x));
    std::vector<double> w;
    for (unsigned int g = 0; g < dp.size(); ++g)
      for (unsigned int i = 0; i < dp[g].size(); i += dim)
        {
          double dot = 0, norm2 = 0;
          for (unsigned int d = 0; d < dim; ++d)
            {
              dot += dp[g][i + d] * dp_1[g][i + d];
              norm2 += dp_1[g][i + d] * dp_1[g][i + d];
            }
          if (std::sqrt(norm2) > 1e-12 * largest)
            w.push_back(dot / norm2);
        }
    return w;
  }

  /** The largest |sum over the grains of dp| at a grid node, relative to
   *  the largest |dp|. */
  double
  momentum_error(const StepScene<dim>                   &scene,
                 const std::vector<std::vector<double>> &dp)
  {
    std::map<unsigned int, Tensor<1, dim>> sum;
    double                                 largest = 0;
    for (unsigned int g = 0; g < dp.size(); ++g)
      scene.grains[g]->for_each_node_with_mass(
        [&](const unsigned int node, const unsigned int i) {
          if (i < dp[g].size())
            for (unsigned int d = 0; d < dim; ++d)
              {
                sum[node][d] += dp[g][i + d];
                largest = std::max(largest, std::abs(dp[g][i + d]));
              }
        });
    double error = 0;
    for (const auto &node : sum)
      error = std::max(error, node.second.norm());
    return error / largest;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  write_file("volume_weighting_01.prm", R"(
subsection Geometry
  set Upper corner = 1, 0.5
  set Number of cells = 16, 8
end
subsection Materials
  subsection Material 1
    set Density = 1000
    set Bulk modulus = 1e6
    set Shear modulus = 5e5
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.1875, 0.125
    set Upper corner = 0.5, 0.375
    set Velocity = 0.1, 0.02
  end
  subsection Grain 2
    set Shape = box
    set Lower corner = 0.53125, 0.0625
    set Upper corner = 0.8125, 0.4375
    set Velocity = -0.1, 0
  end
end
subsection Contact
  set Volume weighting = true
end
)");
  StepScene<dim> scene("volume_weighting_01.prm",
                       StepScene<dim>::ContactFields::normals);
  AssertThrow(scene.prm.grains.grains.size() == 2, ExcInternalError());
  gmpm::parameters::Contact off = scene.prm.contact;
  off.volume_weighting          = false;
  const auto dp_1               = correction(scene, off, 0, 1e-3);
  const auto V_f = weights(correction(scene, scene.prm.contact, 0, 1e-3), dp_1);
  unsigned int n_below_1 = 0;
  double       V_min = 1, V_max = 0;
  for (const double v : V_f)
    {
      n_below_1 += v < 1 - 1e-12;
      V_min = std::min(V_min, v);
      V_max = std::max(V_max, v);
    }
  const unsigned int n_corrected =
    Utilities::MPI::sum(static_cast<unsigned int>(V_f.size()), MPI_COMM_WORLD);
  n_below_1 = Utilities::MPI::sum(n_below_1, MPI_COMM_WORLD);
  V_min     = Utilities::MPI::min(V_min, MPI_COMM_WORLD);
  V_max     = Utilities::MPI::max(V_max, MPI_COMM_WORLD);
  deallog << "corrected grain nodes " << n_corrected << ", with V_f < 1 "
          << n_below_1 << " " << check(n_corrected > 0 && n_below_1 > 0)
          << std::endl;
  deallog << "V_f from " << V_min << " to " << V_max << ", in (0, 1] "
          << check(V_min > 0 && V_max <= 1 + 1e-14) << std::endl;
  deallog << "momentum at the nodes, without and with V_f: "
          << check(momentum_error(scene, dp_1) < 1e-14) << " "
          << check(
               momentum_error(scene,
                              correction(scene, scene.prm.contact, 0, 1e-3)) <
               1e-14)
          << std::endl;

  for (const double tau : {1e-3, 4e-3})
    for (const double s : {2.5e-4, 1e-3, 1e-2})
      {
        const auto dp    = correction(scene, scene.prm.contact, tau, s);
        const auto w     = weights(dp, dp_1);
        double     error = 0;
        AssertThrow(w.size() == V_f.size(), ExcInternalError());
        for (unsigned int k = 0; k < w.size(); ++k)
          error =
            std::max(error,
                     std::abs(w[k] -
                              V_f[k] * s / ((1 - V_f[k]) * tau + V_f[k] * s)));
        error = Utilities::MPI::max(error, MPI_COMM_WORLD);
        deallog << "tau_V " << tau << " s " << s
                << ": weight = V_f s / ((1 - V_f) tau_V + V_f s) "
                << check(error < 1e-14) << ", momentum conserved "
                << check(momentum_error(scene, dp) < 1e-14) << std::endl;
      }
}
