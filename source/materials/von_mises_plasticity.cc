#include <gmpm/materials/material_registry.h>
#include <gmpm/materials/von_mises_plasticity.h>
#include <gmpm/parameters/pattern_tools.h>

#include <cmath>

namespace gmpm
{
  template <int dim>
  VonMisesPlasticity<dim>::VonMisesPlasticity(const double K,
                                              const double mu,
                                              const double rho,
                                              const double sigma_y0,
                                              const double H,
                                              const double eta)
    : MaterialModel<dim>(K, mu, rho)
    , sigma_y0(sigma_y0)
    , H(H)
    , eta(eta)
  {}


  template <int dim>
  unsigned int
  VonMisesPlasticity<dim>::n_state_variables() const
  {
    return dim == 2 ? 2 : 1;
  }


  template <int dim>
  double
  VonMisesPlasticity<dim>::yield_stress(const double eps_p) const
  {
    return sigma_y0 + H * eps_p;
  }


  template <int dim>
  StressUpdate<dim>
  VonMisesPlasticity<dim>::update(const SymmetricTensor<2, dim> &stress,
                                  const ArrayView<const double> &state,
                                  const SymmetricTensor<2, dim> &de,
                                  const double                   dt,
                                  const double                   theta,
                                  const ArrayView<double> &new_state) const
  {
    const SymmetricTensor<2, 3> sigma0 = stress_3d(stress, state);
    const SymmetricTensor<2, 3> de_3   = embed_in_3d<dim>(de, 0.);

    // Elastic predictor, Eq. (40).
    const SymmetricTensor<2, 3> trial =
      sigma0 + (K - 2. / 3. * mu) * trace(de_3) * unit_symmetric_tensor<3>() +
      2 * mu * de_3;
    const SymmetricTensor<2, 3> s_trial = deviator(trial);
    const double                s_norm  = s_trial.norm();
    const double                eps_p0  = state[eps_p_entry];
    const double                overstress =
      s_norm - std::sqrt(2. / 3.) * yield_stress(eps_p0);

    // Radial return (6): de_pl = d lambda s_trial / |s_trial|, with d lambda
    // from the consistency condition |s^1| = sqrt(2/3) sigma_y(eps_p^1), or
    // for the binder |s^1| - sqrt(2/3) sigma_y = 2 eta d lambda / dt.
    double d_lambda = 0;
    if (overstress > 0)
      d_lambda =
        overstress / (2 * mu + 2. / 3. * H + (eta > 0 ? 2 * eta / dt : 0.));
    const SymmetricTensor<2, 3> de_pl =
      d_lambda > 0 ? (d_lambda / s_norm) * s_trial : SymmetricTensor<2, 3>();
    const SymmetricTensor<2, 3> sigma1 = trial - 2 * mu * de_pl;

    new_state[eps_p_entry] = eps_p0 + std::sqrt(2. / 3.) * d_lambda;
    if (dim == 2)
      new_state[sigma_zz_entry] = sigma1[2][2];

    StressUpdate<dim> result;
    result.stress = in_plane_part<dim>(sigma1);
    // Eq. (83), per unit volume.
    result.plastic_work = (theta * sigma1 + (1 - theta) * sigma0) * de_pl;
    result.elastic_stress_work = (sigma1 - sigma0) * (de_3 - de_pl);
    return result;
  }


  template <int dim>
  double
  VonMisesPlasticity<dim>::strain_energy_density(
    const SymmetricTensor<2, dim> &,
    const SymmetricTensor<2, dim> &stress,
    const ArrayView<const double> &state) const
  {
    // (1/2) sigma : T^-1 : sigma = (1/2) e_e : T : e_e, Eq. (78).
    const SymmetricTensor<2, 3> sigma = stress_3d(stress, state);
    const double                p     = trace(sigma);
    const SymmetricTensor<2, 3> s     = deviator(sigma);
    return p * p / (18 * K) + (s * s) / (4 * mu);
  }


  template <int dim>
  SymmetricTensor<2, 3>
  VonMisesPlasticity<dim>::stress_3d(const SymmetricTensor<2, dim> &stress,
                                     const ArrayView<const double> &state) const
  {
    return embed_in_3d<dim>(stress, dim == 2 ? state[sigma_zz_entry] : 0.);
  }


  template <int dim>
  SymmetricTensor<2, 3>
  VonMisesPlasticity<dim>::full_stress(
    const SymmetricTensor<2, dim> &,
    const SymmetricTensor<2, dim> &stress,
    const ArrayView<const double> &state) const
  {
    return stress_3d(stress, state);
  }


  template <int dim>
  double
  VonMisesPlasticity<dim>::equivalent_plastic_strain(
    const ArrayView<const double> &state) const
  {
    return state[eps_p_entry];
  }


  void
  VonMisesParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Yield stress",
                      "3e8",
                      Patterns::Double(),
                      "Initial (uniaxial) yield stress sigma_y0 (Pa) of the "
                      "plastic models: > 0 for 'elastic plastic', >= 0 for "
                      "'viscoplastic binder' (0: a Maxwell fluid in "
                      "shear). In plane strain |sigma_1 - sigma_2| <= "
                      "2/sqrt(3) sigma_y.");
    prm.declare_entry("Hardening modulus",
                      "0",
                      Patterns::Double(),
                      "Linear isotropic hardening modulus H = d sigma_y / d "
                      "eps_p (Pa), >= 0 (0: perfectly plastic); plastic "
                      "models only.");
    prm.declare_entry("Viscosity",
                      "1e3",
                      Patterns::Double(),
                      "Viscosity eta (Pa s) of the 'viscoplastic binder', "
                      "> 0: the overstress |s| - sqrt(2/3) sigma_y equals "
                      "2 eta |de_pl/dt| and relaxes with the time constant "
                      "eta / mu.");
  }


  namespace
  {
    /** Yield stress and hardening modulus, common to both von Mises
     *  models; a binder's yield stress may be zero. */
    void
    parse_yield(VonMisesParameters &p,
                ParameterHandler   &prm,
                const std::string  &path,
                const bool          binder)
    {
      p.yield_stress      = prm.get_double("Yield stress");
      p.hardening_modulus = prm.get_double("Hardening modulus");
      parameters::require(binder ? p.yield_stress >= 0 : p.yield_stress > 0,
                          path + "/Yield stress",
                          prm.get("Yield stress"),
                          binder ? "the yield stress of a binder must be >= "
                                   "0 Pa." :
                                   "the yield stress of an elastic plastic "
                                   "material must be > 0 Pa.");
      parameters::require(p.hardening_modulus >= 0,
                          path + "/Hardening modulus",
                          prm.get("Hardening modulus"),
                          "the hardening modulus must be >= 0 Pa.");
    }
  } // namespace


  void
  VonMisesParameters::parse_parameters(ParameterHandler  &prm,
                                       const std::string &path)
  {
    parse_yield(*this, prm, path, false);
  }


  void
  ViscoplasticBinderParameters::parse_parameters(ParameterHandler  &prm,
                                                 const std::string &path)
  {
    parse_yield(*this, prm, path, true);
    viscosity = prm.get_double("Viscosity");
    parameters::require(viscosity > 0,
                        path + "/Viscosity",
                        prm.get("Viscosity"),
                        "the binder viscosity must be > 0 Pa s.");
  }


  namespace
  {
    template <int dim>
    std::unique_ptr<MaterialModel<dim>>
    create(const parameters::Material &material)
    {
      const auto &p = material.model_parameters_as<VonMisesParameters>();
      return std::make_unique<VonMisesPlasticity<dim>>(material.bulk_modulus,
                                                       material.shear_modulus,
                                                       material.density,
                                                       p.yield_stress,
                                                       p.hardening_modulus,
                                                       p.viscosity);
    }

    const bool elastic_plastic_registered =
      register_material_model<VonMisesParameters>(
        "elastic plastic",
        "von Mises yield |s| = sqrt(2/3) sigma_y, radial return (5)-(6), "
        "sigma_y = sigma_y0 + H eps_p with the equivalent plastic strain "
        "eps_p; plane strain with sigma_zz tracked in 2D.",
        &create<2>,
        &create<3>);

    const bool binder_registered =
      register_material_model<ViscoplasticBinderParameters>(
        "viscoplastic binder",
        "the yield surface of 'elastic plastic' with a linear overstress "
        "law (Bingham-Perzyna), |s| - sqrt(2/3) sigma_y = 2 eta "
        "|de_pl/dt|; under fixed strain the overstress relaxes with the "
        "time constant eta / mu.",
        &create<2>,
        &create<3>);
  } // namespace


  template class VonMisesPlasticity<2>;
  template class VonMisesPlasticity<3>;
} // namespace gmpm
