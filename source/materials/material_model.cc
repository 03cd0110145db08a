#include <gmpm/materials/material_model.h>
#include <gmpm/materials/material_registry.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  template <int dim>
  MaterialModel<dim>::MaterialModel(const double K,
                                    const double mu,
                                    const double rho)
    : K(K)
    , mu(mu)
    , rho(rho)
  {}


  template <int dim>
  double
  MaterialModel<dim>::density() const
  {
    return rho;
  }


  template <int dim>
  double
  MaterialModel<dim>::wave_speed() const
  {
    // Eq. (121): the P-wave speed.
    return std::sqrt((K + 4. / 3. * mu) / rho);
  }


  template <int dim>
  double
  MaterialModel<dim>::bulk_modulus() const
  {
    return K;
  }


  template <int dim>
  double
  MaterialModel<dim>::shear_modulus() const
  {
    return mu;
  }


  template <int dim>
  unsigned int
  MaterialModel<dim>::n_state_variables() const
  {
    return 0;
  }


  template <int dim>
  double
  MaterialModel<dim>::equivalent_plastic_strain(
    const ArrayView<const double> &) const
  {
    return 0;
  }


  template <int dim>
  std::unique_ptr<MaterialModel<dim>>
  create_material_model(const parameters::Material &material)
  {
    const RegisteredMaterialModel &model =
      registered_material_model(material.model);
    if constexpr (dim == 2)
      return model.create_2d(material);
    else
      return model.create_3d(material);
  }


  template <int dim>
  std::vector<std::unique_ptr<MaterialModel<dim>>>
  create_material_models(const parameters::Materials &materials)
  {
    std::vector<std::unique_ptr<MaterialModel<dim>>> models;
    for (const auto &m : materials.materials)
      models.push_back(create_material_model<dim>(m));
    return models;
  }


  template <int dim>
  double
  max_wave_speed(
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material)
  {
    double s = 0;
    for (const unsigned int m : grain_material)
      s = std::max(s, materials[m]->wave_speed());
    return s;
  }


  template <int dim>
  unsigned int
  n_state_variables(
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material)
  {
    unsigned int n = 0;
    for (const unsigned int m : grain_material)
      n = std::max(n, materials[m]->n_state_variables());
    return n;
  }


  template <int dim>
  SymmetricTensor<2, 3>
  embed_in_3d(const SymmetricTensor<2, dim> &t, const double t_zz)
  {
    SymmetricTensor<2, 3> full;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        full[i][j] = t[i][j];
    if (dim == 2)
      full[2][2] = t_zz;
    return full;
  }


  template <int dim>
  SymmetricTensor<2, dim>
  in_plane_part(const SymmetricTensor<2, 3> &t)
  {
    SymmetricTensor<2, dim> part;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        part[i][j] = t[i][j];
    return part;
  }


  template class MaterialModel<2>;
  template class MaterialModel<3>;
  template std::unique_ptr<MaterialModel<2>>
  create_material_model<2>(const parameters::Material &);
  template std::unique_ptr<MaterialModel<3>>
  create_material_model<3>(const parameters::Material &);
  template std::vector<std::unique_ptr<MaterialModel<2>>>
  create_material_models<2>(const parameters::Materials &);
  template std::vector<std::unique_ptr<MaterialModel<3>>>
  create_material_models<3>(const parameters::Materials &);
  template double
  max_wave_speed<2>(const std::vector<std::unique_ptr<MaterialModel<2>>> &,
                    const std::vector<unsigned int> &);
  template double
  max_wave_speed<3>(const std::vector<std::unique_ptr<MaterialModel<3>>> &,
                    const std::vector<unsigned int> &);
  template unsigned int
  n_state_variables<2>(const std::vector<std::unique_ptr<MaterialModel<2>>> &,
                       const std::vector<unsigned int> &);
  template unsigned int
  n_state_variables<3>(const std::vector<std::unique_ptr<MaterialModel<3>>> &,
                       const std::vector<unsigned int> &);
  template SymmetricTensor<2, 3>
  embed_in_3d<2>(const SymmetricTensor<2, 2> &, const double);
  template SymmetricTensor<2, 3>
  embed_in_3d<3>(const SymmetricTensor<2, 3> &, const double);
  template SymmetricTensor<2, 2>
  in_plane_part<2>(const SymmetricTensor<2, 3> &);
  template SymmetricTensor<2, 3>
  in_plane_part<3>(const SymmetricTensor<2, 3> &);
} // namespace gmpm
