#include <gmpm/materials/linear_elastic.h>
#include <gmpm/materials/material_registry.h>

#include <cmath>

namespace gmpm
{
  template <int dim>
  LinearElastic<dim>::LinearElastic(const double K,
                                    const double mu,
                                    const double rho)
    : MaterialModel<dim>(K, mu, rho)
    , lambda(K - 2. / 3. * mu)
  {}


  template <int dim>
  StressUpdate<dim>
  LinearElastic<dim>::update(const SymmetricTensor<2, dim> &stress,
                             const ArrayView<const double> &,
                             const SymmetricTensor<2, dim> &de,
                             const double,
                             const double,
                             const ArrayView<double> &) const
  {
    StressUpdate<dim> result;
    // Eq. (40)/(45): sigma^1 = sigma^0 + T : de.
    result.stress =
      stress + lambda * trace(de) * unit_symmetric_tensor<dim>() + 2 * mu * de;
    result.elastic_stress_work = (result.stress - stress) * de;
    return result;
  }


  template <int dim>
  double
  LinearElastic<dim>::strain_energy_density(
    const SymmetricTensor<2, dim> &strain,
    const SymmetricTensor<2, dim> &,
    const ArrayView<const double> &) const
  {
    // Eq. (78): (1/2) e : T : e.
    const double tr = trace(strain);
    return 0.5 * lambda * tr * tr + mu * (strain * strain);
  }


  template <int dim>
  SymmetricTensor<2, 3>
  LinearElastic<dim>::full_stress(const SymmetricTensor<2, dim> &strain,
                                  const SymmetricTensor<2, dim> &stress,
                                  const ArrayView<const double> &) const
  {
    // Plane strain: e_zz = 0, so sigma_zz = lambda tr(e).
    return embed_in_3d<dim>(stress, lambda * trace(strain));
  }


  namespace
  {
    template <int dim>
    std::unique_ptr<MaterialModel<dim>>
    create(const parameters::Material &material)
    {
      return std::make_unique<LinearElastic<dim>>(material.bulk_modulus,
                                                  material.shear_modulus,
                                                  material.density);
    }

    const bool registered = register_material_model<LinearElasticParameters>(
      "linear elastic",
      "isotropic, small strain, Eq. (2) with constant T.",
      &create<2>,
      &create<3>);
  } // namespace


  template class LinearElastic<2>;
  template class LinearElastic<3>;
} // namespace gmpm
