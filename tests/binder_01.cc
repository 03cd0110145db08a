// Viscoplastic binder (Bingham-Perzyna overstress), eta = 1e3 Pa s,
// mu = 1 GPa, sigma_y = 10 MPa: time constant tau = eta / mu = 1 us. A
// pure shear strain of 5 sigma_y / mu is applied in one step of 1e-15 s
// (practically elastic) and then held fixed. The overstress
// f = |s| - sqrt(2/3) sigma_y decays by the factor 1 / (1 + dt / tau) per
// step (backward Euler, to 1e-12) and follows exp(-t / tau) within
// 2e-3 relative at t = 1, 2, 3 tau with dt = tau / 1000; the stress
// tends to the yield surface, never below it. With sigma_y = 0 the binder
// relaxes to zero deviatoric stress (a Maxwell fluid). The relaxation
// releases stored energy as plastic work: stored + dissipated stays equal
// to the initial stored energy (theta = 1/2) to 1e-9.

#include <gmpm/materials/von_mises_plasticity.h>

#include "tests.h"

namespace
{
  constexpr double K = 2e9, mu = 1e9, eta = 1e3, tau = eta / mu;

  void
  relax(const double sigma_y)
  {
    const gmpm::VonMisesPlasticity<2> binder(K, mu, 1200., sigma_y, 0., eta);
    const double                      k = std::sqrt(2. / 3.) * sigma_y;
    SymmetricTensor<2, 2>             stress, strain, de;
    std::vector<double> state(binder.n_state_variables(), 0.), next(state);

    de[0][1]                = 0.5 * 5 * std::max(sigma_y, 10e6) / mu;
    gmpm::StressUpdate<2> u = binder.update(
      stress, make_array_view(state), de, 1e-15, 0.5, make_array_view(next));
    stress = u.stress;
    strain = de;
    state  = next;
    const double f0 =
      deviator(binder.full_stress(strain, stress, make_array_view(state)))
        .norm() -
      k;
    const double stored0 =
      binder.strain_energy_density(strain, stress, make_array_view(state));

    const double                dt     = tau / 1000;
    const double                factor = 1. / (1. + dt / tau);
    double                      f = f0, dissipated = 0;
    bool                        discrete = true, above = true;
    const SymmetricTensor<2, 2> zero;
    for (unsigned int n = 1; n <= 3000; ++n)
      {
        u = binder.update(
          stress, make_array_view(state), zero, dt, 0.5, make_array_view(next));
        stress = u.stress;
        state  = next;
        dissipated += u.plastic_work;
        const double f_n =
          deviator(binder.full_stress(strain, stress, make_array_view(state)))
            .norm() -
          k;
        discrete = discrete && std::abs(f_n - f * factor) <= 1e-12 * f0;
        above    = above && f_n >= 0;
        f        = f_n;
        if (n % 1000 == 0)
          deallog << "sigma_y = " << sigma_y / 1e6 << " MPa, t = " << n / 1000
                  << " tau: f / f0 = exp(-t / tau) within 2e-3: "
                  << check(std::abs(f / f0 / std::exp(-double(n) / 1000) - 1) <
                           2e-3)
                  << std::endl;
      }
    const double stored =
      binder.strain_energy_density(strain, stress, make_array_view(state));
    deallog << "sigma_y = " << sigma_y / 1e6
            << " MPa: decay factor 1 / (1 + dt / tau) per step to 1e-12: "
            << check(discrete)
            << ", never below the yield surface: " << check(above)
            << ", stored + dissipated = initial stored energy to 1e-9: "
            << check(std::abs(stored + dissipated - stored0) < 1e-9 * stored0)
            << std::endl;
  }
} // namespace


int
main()
{
  initlog();
  relax(10e6);
  relax(0.);
}
