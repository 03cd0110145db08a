// Von Mises return map at one material point in uniaxial (plane) strain,
// e_xx = eps, e_yy = e_zz = 0, loaded to 4 eps_y and unloaded to -4 eps_y
// in steps of eps_y / 10 (K = 10 GPa, mu = 5 GPa, sigma_y0 = 300 MPa,
// H = 1 GPa). Analytic: yield at eps_y = sigma_y0 / (2 mu); in plastic
// flow sigma_xx - sigma_yy = sigma_y(eps_p) and the tangent is
// d sigma_xx / d eps = K + 4 mu H / (3 (3 mu + H)); elastic unloading
// with K + 4 mu / 3 until reverse yield at sigma_xx - sigma_yy =
// -sigma_y(eps_p). In plastic flow |s| = sqrt(2/3) sigma_y(eps_p) to
// round-off (1e-12 relative). With theta = 1/2 the plastic work of each
// step is the trapezoid of sigma_y d eps_p (exact for linear hardening),
// for every step that starts on the yield surface; the two steps that
// cross it start inside, so the total agrees within 1e-3; and the stress work
// sum sigma^(1/2) : de equals the stored energy plus the plastic work.
// The update is side-effect free: same inputs, same bits, state unchanged.
//@ label debug

#include <gmpm/materials/linear_elastic.h>
#include <gmpm/materials/von_mises_plasticity.h>

#include "tests.h"

namespace
{
  constexpr double K = 10e9, mu = 5e9, sigma_y0 = 300e6, H = 1e9;

  double
  relative(const double a, const double b)
  {
    return std::abs(a - b) / std::max(std::abs(b), 1.);
  }
} // namespace


int
main()
{
  initlog();
  const gmpm::VonMisesPlasticity<2> model(K, mu, 1000., sigma_y0, H, 0.);
  const double                      eps_y = sigma_y0 / (2 * mu);
  const double                      d     = eps_y / 10;

  SymmetricTensor<2, 2> stress, strain, de;
  de[0][0] = d;
  std::vector<double> state(model.n_state_variables(), 0.), next(state);

  bool loading_ok = true, unloading_ok = true, consistent = true,
       dissipation_nonnegative = true, deterministic = true;
  double yield_strain = -1, reverse_yield_strain = 0, max_consistency = 0;
  bool   previous_plastic = false, previous_loading = true, exact_steps = true;
  double plastic_work = 0, stress_work = 0, analytic_plastic_work = 0;
  double eps = 0, eps_p_at_unloading = 0, sigma_at_unloading = 0;
  const double tangent = K + 4 * mu * H / (3 * (3 * mu + H));
  const double elastic = K + 4. / 3. * mu;

  // 40 steps up to 4 eps_y, then 80 down to -4 eps_y.
  for (unsigned int n = 0; n < 120; ++n)
    {
      const double                sign   = n < 40 ? 1. : -1.;
      const SymmetricTensor<2, 2> step   = sign * de;
      const std::vector<double>   before = state;
      const gmpm::StressUpdate<2> u      = model.update(
        stress, make_array_view(state), step, 1e-6, 0.5, make_array_view(next));
      std::vector<double>         next_again(next.size());
      const gmpm::StressUpdate<2> v = model.update(stress,
                                                   make_array_view(state),
                                                   step,
                                                   1e-6,
                                                   0.5,
                                                   make_array_view(next_again));
      deterministic = deterministic && state == before && next == next_again &&
                      u.stress == v.stress && u.plastic_work == v.plastic_work;

      const double                eps_p0 = state[0], eps_p1 = next[0];
      const SymmetricTensor<2, 3> full =
        model.full_stress(strain, u.stress, make_array_view(next));
      stress_work += (0.5 * (stress + u.stress)) * step;
      plastic_work += u.plastic_work;
      dissipation_nonnegative = dissipation_nonnegative && u.plastic_work >= 0;
      eps += sign * d;
      strain += step;
      const double difference = full[0][0] - full[1][1];

      if (eps_p1 > eps_p0)
        {
          const double analytic = sigma_y0 * (eps_p1 - eps_p0) +
                                  0.5 * H * (eps_p1 * eps_p1 - eps_p0 * eps_p0);
          analytic_plastic_work += analytic;
          // From a state on the yield surface in the same direction of flow.
          if (previous_plastic && (n < 40) == previous_loading)
            exact_steps =
              exact_steps && relative(u.plastic_work, analytic) < 1e-12;
          previous_plastic = true;
          const double c =
            std::abs(deviator(full).norm() /
                       (std::sqrt(2. / 3.) * model.yield_stress(eps_p1)) -
                     1.);
          max_consistency = std::max(max_consistency, c);
          consistent      = consistent && c < 1e-12;
          if (n < 40)
            {
              if (yield_strain < 0)
                yield_strain = eps - d;
              loading_ok =
                loading_ok &&
                relative(difference, model.yield_stress(eps_p1)) < 1e-12 &&
                relative(u.stress[0][0] - stress[0][0], tangent * d) < 1e-9;
            }
          else
            {
              if (reverse_yield_strain == 0)
                reverse_yield_strain = eps + d;
              unloading_ok =
                unloading_ok &&
                relative(-difference, model.yield_stress(eps_p1)) < 1e-12;
            }
        }
      else
        previous_plastic = false;
      previous_loading = n < 40;
      if (eps_p1 == eps_p0 && n >= 40)
        unloading_ok = unloading_ok && relative(stress[0][0] - u.stress[0][0],
                                                elastic * d) < 1e-9;
      if (n == 39)
        {
          eps_p_at_unloading = eps_p1;
          sigma_at_unloading = full[0][0] - full[1][1];
        }
      stress = u.stress;
      state  = next;
    }

  deallog
    << "yield at eps_y = sigma_y0 / (2 mu) (first plastic step starts there): "
    << check(relative(yield_strain, eps_y) < 1e-9) << std::endl;
  deallog << "plastic loading: sigma_xx - sigma_yy = sigma_y(eps_p), tangent "
             "K + 4 mu H / (3 (3 mu + H)): "
          << check(loading_ok) << std::endl;
  deallog << "hardening: sigma_y at unloading = sigma_y0 + H eps_p: "
          << check(relative(sigma_at_unloading,
                            sigma_y0 + H * eps_p_at_unloading) < 1e-12)
          << std::endl;
  // Elastic unloading spans 2 sigma_y(eps_p) / (2 mu) of strain.
  deallog << "elastic unloading with K + 4 mu / 3, reverse yield after "
             "sigma_y(eps_p) / mu: "
          << check(unloading_ok &&
                   std::abs(reverse_yield_strain -
                            (4 * eps_y - sigma_at_unloading / mu)) < 1.01 * d)
          << std::endl;
  deallog << "consistency |s| = sqrt(2/3) sigma_y(eps_p) to 1e-12: "
          << check(consistent) << std::endl;
  deallog << "plastic work >= 0 every step: " << check(dissipation_nonnegative)
          << std::endl;
  deallog
    << "plastic work of a step from the yield surface = int sigma_y d eps_p to 1e-12: "
    << check(exact_steps) << std::endl;
  // The two steps that cross the yield surface start inside it.
  deallog << "total plastic work = int sigma_y d eps_p within 1e-3: "
          << check(relative(plastic_work, analytic_plastic_work) < 1e-3)
          << std::endl;
  const double stored =
    model.strain_energy_density(strain, stress, make_array_view(state));
  deallog << "stress work = stored energy + plastic work to 1e-12: "
          << check(relative(stress_work, stored + plastic_work) < 1e-12)
          << std::endl;
  deallog << "side-effect free and deterministic: " << check(deterministic)
          << std::endl;
  deallog << "elastic model stores no state: "
          << check(gmpm::create_material_model<2>(
                     gmpm::parameters::Material{
                       "e",
                       "linear elastic",
                       1000.,
                       K,
                       mu,
                       std::make_shared<gmpm::LinearElasticParameters>()})
                     ->n_state_variables() == 0)
          << std::endl;
}
