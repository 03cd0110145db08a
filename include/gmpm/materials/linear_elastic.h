#ifndef gmpm_materials_linear_elastic_h
#define gmpm_materials_linear_elastic_h

#include <gmpm/materials/material_model.h>

namespace gmpm
{
  /** The linear elastic model has no entries beyond the elastic constants
   *  every material has. */
  struct LinearElasticParameters : parameters::ModelParameters
  {
    static void
    declare_parameters(ParameterHandler &)
    {}
    void
    parse_parameters(ParameterHandler &, const std::string &)
    {}
  };

  /**
   * Isotropic linear elasticity, T = lambda I x I + 2 mu II with the Lame
   * constant lambda = K - 2 mu / 3. In 2D the strain is plane (e_zz = 0),
   * so the in-plane P-wave modulus lambda + 2 mu = K + 4 mu / 3 is that of
   * Eq. (121).
   */
  template <int dim>
  class LinearElastic : public MaterialModel<dim>
  {
  public:
    /** @p K bulk modulus (Pa), @p mu shear modulus (Pa), @p rho (kg/m^3). */
    LinearElastic(const double K, const double mu, const double rho);

    StressUpdate<dim>
    update(const SymmetricTensor<2, dim> &stress,
           const ArrayView<const double> &state,
           const SymmetricTensor<2, dim> &de,
           const double                   dt,
           const double                   theta,
           const ArrayView<double>       &new_state) const override;

    double
    strain_energy_density(const SymmetricTensor<2, dim> &strain,
                          const SymmetricTensor<2, dim> &stress,
                          const ArrayView<const double> &state) const override;

    SymmetricTensor<2, 3>
    full_stress(const SymmetricTensor<2, dim> &strain,
                const SymmetricTensor<2, dim> &stress,
                const ArrayView<const double> &state) const override;

  private:
    /** Lame constant lambda = K - 2 mu / 3 (Pa). */
    const double lambda;
    using MaterialModel<dim>::mu;
  };
} // namespace gmpm

#endif
