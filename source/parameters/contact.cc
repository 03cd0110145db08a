#include <gmpm/parameters/contact.h>
#include <gmpm/parameters/materials.h>
#include <gmpm/parameters/pattern_tools.h>

#include <deal.II/base/utilities.h>

namespace gmpm
{
  namespace parameters
  {
    void
    Contact::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        prm.declare_entry("Volume weighting",
                          "true",
                          Patterns::Bool(),
                          "Scale the contact correction at a node by the "
                          "volume fraction V_f = sum_p V_p s_ip / V_i of all "
                          "grains, Eq. (55); false applies the full "
                          "correction of Eqs. (51)-(52) (the paper compares "
                          "both in Section 8.5).");
        prm.declare_entry("Friction coefficient",
                          "0",
                          Patterns::Double(0),
                          "Coulomb friction coefficient mu (-) between grains "
                          "whose pair of materials is not listed in "
                          "'Friction coefficients', Eqs. (52)-(54).");
        prm.declare_entry("Friction coefficients",
                          "",
                          Patterns::Anything(),
                          "Coulomb coefficients of particular pairs of "
                          "materials: a comma separated list of "
                          "'material_a : material_b : mu' (-).");
      }
      prm.leave_subsection();
    }


    void
    Contact::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        volume_weighting = prm.get_bool("Volume weighting");
        default_friction = prm.get_double("Friction coefficient");
        friction_list    = prm.get("Friction coefficients");
      }
      prm.leave_subsection();
    }


    void
    Contact::resolve(const Materials &materials)
    {
      const unsigned int n = materials.materials.size();
      friction.assign(n, std::vector<double>(n, default_friction));
      const std::string entry = "Contact/Friction coefficients";
      for (const std::string &item :
           Utilities::split_string_list(friction_list, ','))
        {
          const std::vector<std::string> parts =
            Utilities::split_string_list(item, ':');
          require(parts.size() == 3,
                  entry,
                  item,
                  "each item must read 'material_a : material_b : mu'.");
          const unsigned int a  = materials.index(parts[0], entry);
          const unsigned int b  = materials.index(parts[1], entry);
          double             mu = -1;
          try
            {
              mu = Utilities::string_to_double(parts[2]);
            }
          catch (...)
            {}
          require(mu >= 0, entry, item, "mu must be a number >= 0.");
          friction[a][b] = friction[b][a] = mu;
        }
    }
  } // namespace parameters
} // namespace gmpm
