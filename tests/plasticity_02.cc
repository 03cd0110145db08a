// Von Mises plasticity in plane strain under pure shear and under a
// pseudo-random sequence of strain increments (volumetric and deviatoric,
// fixed seed), theta = 1/2 and 1: |sigma_1 - sigma_2| never exceeds
// 2/sqrt(3) sigma_y(eps_p) (1 + 1e-12), the paper's bound (346 MPa for
// sigma_y = 300 MPa); in pure shear with H = 0 plastic flow sits on it
// (to 1e-12); the plastic work of every step is >= 0; eps_p never
// decreases. In 3D the same checks with the x-y principal stresses.

#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/materials/von_mises_plasticity.h>

#include <random>

#include "tests.h"

namespace
{
  constexpr double K = 11.36e9, mu = 7.48e9, sigma_y0 = 300e6;

  /** In-plane principal stress difference of @p full. */
  double
  difference(const SymmetricTensor<2, 3> &full)
  {
    const double half = 0.5 * (full[0][0] - full[1][1]);
    return 2 * std::sqrt(half * half + full[0][1] * full[0][1]);
  }

  template <int dim>
  void
  run(const double H, const double theta, const bool pure_shear)
  {
    const gmpm::VonMisesPlasticity<dim>    model(K, mu, 1900., sigma_y0, H, 0.);
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    const double                           eps_y = sigma_y0 / (2 * mu);

    SymmetricTensor<2, dim> stress, strain;
    std::vector<double>     state(model.n_state_variables(), 0.), next(state);
    bool bounded = true, on_bound = true, nonnegative = true, monotone = true;
    unsigned int plastic_steps = 0;
    for (unsigned int n = 0; n < 2000; ++n)
      {
        SymmetricTensor<2, dim> de;
        if (pure_shear)
          de[0][1] = (n < 1000 ? 1. : -1.) * 0.05 * eps_y;
        else
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = i; j < dim; ++j)
              de[i][j] = 0.3 * eps_y * uniform(random);
        const gmpm::StressUpdate<dim> u = model.update(stress,
                                                       make_array_view(state),
                                                       de,
                                                       1e-9,
                                                       theta,
                                                       make_array_view(next));
        strain += de;
        const SymmetricTensor<2, 3> full =
          model.full_stress(strain, u.stress, make_array_view(next));
        const double bound = 2. / std::sqrt(3.) * model.yield_stress(next[0]);
        bounded            = bounded && difference(full) <= bound * (1 + 1e-12);
        nonnegative        = nonnegative && u.plastic_work >= 0;
        monotone           = monotone && next[0] >= state[0];
        if (next[0] > state[0])
          {
            ++plastic_steps;
            if (pure_shear && H == 0)
              on_bound =
                on_bound && std::abs(difference(full) / bound - 1) < 1e-12;
          }
        stress = u.stress;
        state  = next;
      }
    deallog << dim << "D " << (pure_shear ? "pure shear" : "random increments")
            << ", H = " << H << ", theta = " << theta
            << ": plastic steps > 0: " << check(plastic_steps > 0)
            << ", |sigma_1 - sigma_2| <= 2/sqrt(3) sigma_y: " << check(bounded);
    if (pure_shear && H == 0)
      deallog << ", on the bound in plastic flow: " << check(on_bound);
    deallog << ", plastic work >= 0: " << check(nonnegative)
            << ", eps_p non-decreasing: " << check(monotone) << std::endl;
  }
} // namespace


int
main()
{
  initlog();
  deallog << "2/sqrt(3) sigma_y0 = " << 2. / std::sqrt(3.) * sigma_y0 / 1e6
          << " MPa" << std::endl;
  for (const double theta : {0.5, 1.})
    {
      run<2>(0., theta, true);
      run<2>(2e9, theta, true);
      run<2>(0., theta, false);
      run<2>(2e9, theta, false);
      run<3>(0., theta, false);
    }
}
