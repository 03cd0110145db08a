#ifndef gmpm_materials_von_mises_plasticity_h
#define gmpm_materials_von_mises_plasticity_h

#include <gmpm/materials/material_model.h>

namespace gmpm
{
  /**
   * The entries of the von Mises models ('elastic plastic') in their
   * material's subsection: Yield stress, Hardening modulus.
   */
  struct VonMisesParameters : parameters::ModelParameters
  {
    /** Initial yield stress sigma_y0 (Pa). */
    double yield_stress;
    /** Linear isotropic hardening modulus H = d sigma_y / d eps_p (Pa). */
    double hardening_modulus;
    /** Binder viscosity eta (Pa s); zero for the rate-independent model. */
    double viscosity = 0;

    /** Declares the Viscosity of the binder too (one set of entries for
     *  both models). */
    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm, const std::string &path);
  };

  /** The entries of the 'viscoplastic binder': those of the von Mises
   *  model, a yield stress that may be zero, and a Viscosity > 0. */
  struct ViscoplasticBinderParameters : VonMisesParameters
  {
    void
    parse_parameters(ParameterHandler &prm, const std::string &path);
  };

  /**
   * Isotropic linear elasticity with von Mises (J2) plasticity, Eqs. (5)-(6):
   * e = e_e + e_pl, de_pl/dt = (d lambda/dt) s / |s| with the deviatoric
   * stress s, and the yield surface |s| = sqrt(2/3) sigma_y(eps_p),
   * sigma_y = sigma_y0 + H eps_p, with the equivalent plastic strain
   * eps_p = sqrt(2/3) lambda. The update is an elastic predictor and a
   * radial return along s_trial / |s_trial| (backward Euler, exact for
   * linear hardening), computed in 3D; in 2D the strain is plane
   * (de_zz = 0) and sigma_zz is tracked.
   *
   * With a viscosity eta > 0 (the viscoplastic binder) the return is of
   * the linear overstress (Bingham-Perzyna) type: |s| - sqrt(2/3) sigma_y
   * = 2 eta |de_pl/dt|, so that under fixed strain the overstress decays
   * as exp(-t mu / eta); eta = 0 is the rate-independent model.
   *
   * State per point: eps_p, and sigma_zz in 2D.
   */
  template <int dim>
  class VonMisesPlasticity : public MaterialModel<dim>
  {
  public:
    /**
     * @p K bulk modulus (Pa), @p mu shear modulus (Pa), @p rho (kg/m^3),
     * @p sigma_y0 initial yield stress (Pa), @p H hardening modulus (Pa),
     * @p eta viscosity (Pa s).
     */
    VonMisesPlasticity(const double K,
                       const double mu,
                       const double rho,
                       const double sigma_y0,
                       const double H,
                       const double eta);

    unsigned int
    n_state_variables() const override;

    StressUpdate<dim>
    update(const SymmetricTensor<2, dim> &stress,
           const ArrayView<const double> &state,
           const SymmetricTensor<2, dim> &de,
           const double                   dt,
           const double                   theta,
           const ArrayView<double>       &new_state) const override;

    /** From the stress: (tr sigma)^2 / (18 K) + |s|^2 / (4 mu). */
    double
    strain_energy_density(const SymmetricTensor<2, dim> &strain,
                          const SymmetricTensor<2, dim> &stress,
                          const ArrayView<const double> &state) const override;

    SymmetricTensor<2, 3>
    full_stress(const SymmetricTensor<2, dim> &strain,
                const SymmetricTensor<2, dim> &stress,
                const ArrayView<const double> &state) const override;

    double
    equivalent_plastic_strain(
      const ArrayView<const double> &state) const override;

    /** Yield stress sigma_y(eps_p) (Pa). */
    double
    yield_stress(const double eps_p) const;

  private:
    /** Offsets into the state. */
    static constexpr unsigned int eps_p_entry    = 0;
    static constexpr unsigned int sigma_zz_entry = 1;

    /** The 3D stress: @p stress with sigma_zz from @p state in 2D. */
    SymmetricTensor<2, 3>
    stress_3d(const SymmetricTensor<2, dim> &stress,
              const ArrayView<const double> &state) const;

    using MaterialModel<dim>::K;
    using MaterialModel<dim>::mu;
    const double sigma_y0;
    const double H;
    const double eta;
  };
} // namespace gmpm

#endif
