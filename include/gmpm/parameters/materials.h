#ifndef gmpm_parameters_materials_h
#define gmpm_parameters_materials_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** Most materials of a scene ('Material N' subsections). */
    constexpr unsigned int max_materials = 1000;

    /** Constitutive models a material can use (materials/ module). */
    enum class MaterialModel
    {
      /** Eq. (2) with constant T. */
      linear_elastic,
      /** Von Mises yield, radial return (5)-(6), linear hardening. */
      elastic_plastic,
      /** Von Mises overstress with a viscosity (Bingham-Perzyna). */
      viscoplastic_binder
    };

    /** One subsection "Materials/Material N". */
    struct Material
    {
      std::string   name;
      MaterialModel model;
      /** Mass density rho (kg/m^3). */
      double density;
      /** Bulk modulus K (Pa); the paper's "bulk modulus lambda", Eq. (121). */
      double bulk_modulus;
      /** Shear modulus mu (Pa). */
      double shear_modulus;
      /** Initial yield stress sigma_y0 (Pa); plastic models only. */
      double yield_stress = 0;
      /** Linear isotropic hardening modulus H = d sigma_y / d eps_p (Pa). */
      double hardening_modulus = 0;
      /** Binder viscosity eta (Pa s); zero for rate-independent models. */
      double viscosity = 0;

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
