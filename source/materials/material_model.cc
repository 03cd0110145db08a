#include <gmpm/materials/linear_elastic.h>
#include <gmpm/materials/material_model.h>

namespace gmpm
{
  template <int dim>
  std::unique_ptr<MaterialModel<dim>>
  create_material_model(const parameters::Material &material)
  {
    switch (material.model)
      {
        case parameters::MaterialModel::linear_elastic:
          return std::make_unique<LinearElastic<dim>>(material.bulk_modulus,
                                                      material.shear_modulus,
                                                      material.density);
      }
    AssertThrow(false, ExcMessage("Unknown material model."));
    return nullptr;
  }


  template std::unique_ptr<MaterialModel<2>>
  create_material_model<2>(const parameters::Material &);
  template std::unique_ptr<MaterialModel<3>>
  create_material_model<3>(const parameters::Material &);
} // namespace gmpm
