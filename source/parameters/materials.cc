#include <gmpm/parameters/materials.h>
#include <gmpm/parameters/pattern_tools.h>

namespace gmpm
{
  namespace parameters
  {
    void
    Material::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Name",
                        "grain",
                        Patterns::Anything(),
                        "Name by which grains refer to this material.");
      prm.declare_entry("Model",
                        "linear elastic",
                        Patterns::Selection(
                          "linear elastic|elastic plastic|viscoplastic binder"),
                        "Constitutive model. 'linear elastic': isotropic, "
                        "small strain, Eq. (2) with constant T. 'elastic "
                        "plastic': von Mises yield |s| = sqrt(2/3) sigma_y, "
                        "radial return (5)-(6), sigma_y = sigma_y0 + H "
                        "eps_p with the equivalent plastic strain eps_p; "
                        "plane strain with sigma_zz tracked in 2D. "
                        "'viscoplastic binder': the same yield surface with "
                        "a linear overstress law (Bingham-Perzyna), "
                        "|s| - sqrt(2/3) sigma_y = 2 eta |de_pl/dt|; under "
                        "fixed strain the overstress relaxes with the time "
                        "constant eta / mu.");
      prm.declare_entry("Density",
                        "1000",
                        Patterns::Double(),
                        "Mass density rho (kg/m^3), > 0.");
      prm.declare_entry("Elastic constants",
                        "bulk and shear",
                        Patterns::Selection("bulk and shear|Young and Poisson"),
                        "Which pair of elastic constants is given below.");
      prm.declare_entry("Bulk modulus",
                        "1e9",
                        Patterns::Double(),
                        "Bulk modulus K (Pa), > 0 (the paper's 'bulk modulus "
                        "lambda' in Tables II and IV).");
      prm.declare_entry("Shear modulus",
                        "1e9",
                        Patterns::Double(),
                        "Shear modulus mu (Pa), > 0.");
      prm.declare_entry("Young's modulus",
                        "1e9",
                        Patterns::Double(),
                        "Young's modulus E (Pa), > 0.");
      prm.declare_entry("Poisson's ratio",
                        "0.3",
                        Patterns::Double(),
                        "Poisson's ratio nu (-), -1 < nu < 0.5.");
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


    void
    Material::parse_parameters(ParameterHandler &prm, const std::string &path)
    {
      name = prm.get("Name");
      require(!name.empty(), path + "/Name", name, "must not be empty.");
      const std::string model_name = prm.get("Model");
      model =
        model_name == "linear elastic"  ? MaterialModel::linear_elastic :
        model_name == "elastic plastic" ? MaterialModel::elastic_plastic :
                                          MaterialModel::viscoplastic_binder;
      density = prm.get_double("Density");
      require(density > 0,
              path + "/Density",
              prm.get("Density"),
              "the density must be > 0 kg/m^3.");
      if (prm.get("Elastic constants") == "bulk and shear")
        {
          bulk_modulus  = prm.get_double("Bulk modulus");
          shear_modulus = prm.get_double("Shear modulus");
          require(bulk_modulus > 0,
                  path + "/Bulk modulus",
                  prm.get("Bulk modulus"),
                  "the bulk modulus must be > 0 Pa.");
          require(shear_modulus > 0,
                  path + "/Shear modulus",
                  prm.get("Shear modulus"),
                  "the shear modulus must be > 0 Pa.");
        }
      else
        {
          const double E  = prm.get_double("Young's modulus");
          const double nu = prm.get_double("Poisson's ratio");
          require(E > 0,
                  path + "/Young's modulus",
                  prm.get("Young's modulus"),
                  "Young's modulus must be > 0 Pa.");
          require(nu > -1 && nu < 0.5,
                  path + "/Poisson's ratio",
                  prm.get("Poisson's ratio"),
                  "Poisson's ratio must satisfy -1 < nu < 0.5.");
          bulk_modulus  = E / (3 * (1 - 2 * nu));
          shear_modulus = E / (2 * (1 + nu));
        }
      if (model == MaterialModel::linear_elastic)
        return;
      yield_stress      = prm.get_double("Yield stress");
      hardening_modulus = prm.get_double("Hardening modulus");
      if (model == MaterialModel::elastic_plastic)
        require(yield_stress > 0,
                path + "/Yield stress",
                prm.get("Yield stress"),
                "the yield stress of an elastic plastic material must be "
                "> 0 Pa.");
      else
        require(yield_stress >= 0,
                path + "/Yield stress",
                prm.get("Yield stress"),
                "the yield stress of a binder must be >= 0 Pa.");
      require(hardening_modulus >= 0,
              path + "/Hardening modulus",
              prm.get("Hardening modulus"),
              "the hardening modulus must be >= 0 Pa.");
      if (model == MaterialModel::viscoplastic_binder)
        {
          viscosity = prm.get_double("Viscosity");
          require(viscosity > 0,
                  path + "/Viscosity",
                  prm.get("Viscosity"),
                  "the binder viscosity must be > 0 Pa s.");
        }
    }


    void
    Materials::declare_parameters(ParameterHandler  &prm,
                                  const unsigned int n_materials)
    {
      prm.enter_subsection("Materials");
      {
        prm.declare_entry("Number of materials",
                          "1",
                          Patterns::Integer(1),
                          "How many subsections 'Material 1', 'Material 2', "
                          "... follow.");
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            prm.enter_subsection("Material " + std::to_string(m + 1));
            Material::declare_parameters(prm);
            prm.leave_subsection();
          }
      }
      prm.leave_subsection();
    }


    void
    Materials::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Materials");
      {
        const unsigned int n = prm.get_integer("Number of materials");
        materials.resize(n);
        for (unsigned int m = 0; m < n; ++m)
          {
            const std::string section = "Material " + std::to_string(m + 1);
            prm.enter_subsection(section);
            materials[m].parse_parameters(prm, "Materials/" + section);
            prm.leave_subsection();
            for (unsigned int k = 0; k < m; ++k)
              require(materials[k].name != materials[m].name,
                      "Materials/" + section + "/Name",
                      materials[m].name,
                      "another material has the same name.");
          }
      }
      prm.leave_subsection();
    }


    unsigned int
    Materials::index(const std::string &name, const std::string &entry) const
    {
      for (unsigned int m = 0; m < materials.size(); ++m)
        if (materials[m].name == name)
          return m;
      std::string known;
      for (const auto &m : materials)
        known += (known.empty() ? "" : ", ") + m.name;
      require(false,
              entry,
              name,
              "no material of that name (known: " + known + ").");
      return 0;
    }
  } // namespace parameters
} // namespace gmpm
