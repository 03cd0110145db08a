#ifndef gmpm_materials_material_registry_h
#define gmpm_materials_material_registry_h

#include <gmpm/materials/material_model.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <memory>
#include <string>

namespace gmpm
{
  /**
   * A constitutive model known by its name in 'Materials/Material N/Model':
   * how it declares and parses its own entries of the material's
   * subsection, and how it is built from the parsed material. Models
   * register themselves in their source file (register_material_model),
   * so adding one touches no other file.
   */
  struct RegisteredMaterialModel
  {
    /** What the model is, for the help of the Model entry. */
    std::string description;
    /** Declare the model's entries in the current subsection. Models that
     *  share entries share this function, which is called once. */
    void (*declare_parameters)(ParameterHandler &prm);
    /** Parse them; @p path names the subsection in error messages. */
    std::shared_ptr<const parameters::ModelParameters> (
      *parse_parameters)(ParameterHandler &prm, const std::string &path);
    std::unique_ptr<MaterialModel<2>> (*create_2d)(
      const parameters::Material &material);
    std::unique_ptr<MaterialModel<3>> (*create_3d)(
      const parameters::Material &material);
  };

  /** The registered models by name. */
  const std::map<std::string, RegisteredMaterialModel> &
  registered_material_models();

  /** The model called @p name; throws if none is. */
  const RegisteredMaterialModel &
  registered_material_model(const std::string &name);

  /** Add @p model under @p name (a name is registered once). Returns true,
   *  so that a static constant can hold the registration. */
  bool
  add_material_model(const std::string             &name,
                     const RegisteredMaterialModel &model);

  /**
   * Register the model @p name whose own parameters are @p Parameters, a
   * parameters::ModelParameters with a static declare_parameters(prm) and
   * parse_parameters(prm, path), built by @p create_2d and @p create_3d.
   */
  template <class Parameters>
  bool
  register_material_model(const std::string &name,
                          const std::string &description,
                          std::unique_ptr<MaterialModel<2>> (*create_2d)(
                            const parameters::Material &),
                          std::unique_ptr<MaterialModel<3>> (*create_3d)(
                            const parameters::Material &))
  {
    return add_material_model(
      name,
      {description,
       &Parameters::declare_parameters,
       [](ParameterHandler &prm, const std::string &path)
         -> std::shared_ptr<const parameters::ModelParameters> {
         auto parameters = std::make_shared<Parameters>();
         parameters->parse_parameters(prm, path);
         return parameters;
       },
       create_2d,
       create_3d});
  }
} // namespace gmpm

#endif
