#include <gmpm/materials/material_registry.h>

namespace gmpm
{
  namespace
  {
    std::map<std::string, RegisteredMaterialModel> &
    registry()
    {
      static std::map<std::string, RegisteredMaterialModel> models;
      return models;
    }
  } // namespace


  const std::map<std::string, RegisteredMaterialModel> &
  registered_material_models()
  {
    return registry();
  }


  const RegisteredMaterialModel &
  registered_material_model(const std::string &name)
  {
    const auto model = registry().find(name);
    AssertThrow(model != registry().end(),
                ExcMessage("No material model is registered as '" + name +
                           "'."));
    return model->second;
  }


  bool
  add_material_model(const std::string             &name,
                     const RegisteredMaterialModel &model)
  {
    AssertThrow(registry().emplace(name, model).second,
                ExcMessage("The material model '" + name +
                           "' is registered twice."));
    return true;
  }
} // namespace gmpm
