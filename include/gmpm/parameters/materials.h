#ifndef gmpm_parameters_materials_h
#define gmpm_parameters_materials_h

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** Most materials of a scene ('Material N' subsections). */
    constexpr unsigned int max_materials = 1000;

    /**
     * The entries a constitutive model declares for itself in its
     * material's subsection: each model of the materials/ module derives
     * its own, with a static declare_parameters(prm) and
     * parse_parameters(prm, path) (materials/material_registry.h).
     */
    struct ModelParameters
    {
      virtual ~ModelParameters() = default;
    };

    /** One subsection "Materials/Material N". */
    struct Material
    {
      std::string name;
      /** The registered name of the constitutive model. */
      std::string model;
      /** Mass density rho (kg/m^3). */
      double density;
      /** Bulk modulus K (Pa); the paper's "bulk modulus lambda", Eq. (121). */
      double bulk_modulus;
      /** Shear modulus mu (Pa). */
      double shear_modulus;
      /** The model's own parameters. */
      std::shared_ptr<const ModelParameters> model_parameters;

      /** The model's parameters as the type @p Parameters its model parses. */
      template <class Parameters>
      const Parameters &
      model_parameters_as() const
      {
        const auto *p =
          dynamic_cast<const Parameters *>(model_parameters.get());
        AssertThrow(p != nullptr,
                    ExcMessage("Internal error: the material '" + name +
                               "' has no parameters of its model '" + model +
                               "'."));
        return *p;
      }

      /** Declare the common entries and those of every registered model. */
      static void
      declare_parameters(ParameterHandler &prm);
      /** @p path names the subsection in error messages. */
      void
      parse_parameters(ParameterHandler &prm, const std::string &path);
    };

    /** Subsection "Materials": a list of named materials. */
    struct Materials
    {
      std::vector<Material> materials;

      /** Declare "Number of materials" and @p n_materials subsections. */
      static void
      declare_parameters(ParameterHandler &prm, const unsigned int n_materials);
      void
      parse_parameters(ParameterHandler &prm);

      /** Index of the material called @p name; throws naming @p entry. */
      unsigned int
      index(const std::string &name, const std::string &entry) const;
    };
  } // namespace parameters
} // namespace gmpm

#endif
