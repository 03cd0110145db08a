#include <gmpm/materials/material_registry.h>
#include <gmpm/parameters/materials.h>
#include <gmpm/parameters/pattern_tools.h>

#include <set>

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
      std::string names, help = "Constitutive model.";
      for (const auto &[name, model] : registered_material_models())
        {
          names += (names.empty() ? "" : "|") + name;
          help += " '" + name + "': " + model.description;
        }
      prm.declare_entry("Model",
                        "linear elastic",
                        Patterns::Selection(names),
                        help);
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
      std::set<void (*)(ParameterHandler &)> declared;
      for (const auto &[name, model] : registered_material_models())
        if (declared.insert(model.declare_parameters).second)
          model.declare_parameters(prm);
    }


    void
    Material::parse_parameters(ParameterHandler &prm, const std::string &path)
    {
      name = prm.get("Name");
      require(!name.empty(), path + "/Name", name, "must not be empty.");
      model   = prm.get("Model");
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
      model_parameters =
        registered_material_model(model).parse_parameters(prm, path);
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
