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
        prm.declare_entry(
          "Overlap repulsion",
          "false",
          Patterns::Bool(),
          "With volume weighting: true lets V_f exceed 1 where the grains' "
          "points interpenetrate, so that the correction overshoots the "
          "centre-of-mass velocity and the grains repel (Eq. (55) as the "
          "paper states it); false limits V_f to 1: the approach is stopped "
          "fully where the grains' material fills the node and never "
          "reversed. The overshoot is a velocity reversal, not the force of "
          "a potential: under a sustained load it adds energy at the "
          "contacts until the run blows up, with either integrator "
          "(benchmarks/README.md, 'Volume weighting under a sustained "
          "load').");
        prm.declare_entry(
          "Volume weighting time",
          "0",
          Patterns::Double(0),
          "tau_V of volume weighting, in wave crossings of a cell: tau_V = "
          "this number times dx / c, with dx the smallest cell edge and c "
          "the fastest wave speed (121) of the grains' materials (-). 0: "
          "every correction removes the fraction V_f of the approach "
          "momentum, Eq. (55) as the paper applies it in its explicit steps; "
          "the fraction 1 - V_f passes through the contact in every step, so "
          "under a sustained load the grains interpenetrate at a rate that "
          "grows with the time step and the contact force falls with it "
          "(benchmarks/README.md, 'Volume weighting at any time step'). "
          "> 0: the correction is the backward-Euler step, over the "
          "correction's time s, of a relaxation of the approach velocity at "
          "the rate V_f / ((1 - V_f) tau_V): it removes the fraction "
          "V_f s / ((1 - V_f) tau_V + V_f s), which is V_f when s = tau_V "
          "and 1 where V_f = 1; s = theta dt for the implicit integrator, dt "
          "for the explicit step's correction and 0 for its constraint on "
          "v^0 ('Explicit stress velocity'). The leak through a contact then "
          "does not depend on dt, so that explicit and implicit runs at any "
          "step agree, and it shrinks with dx. 0.25 is the explicit CFL step "
          "at the default 'CFL number', at which an explicit correction "
          "removes V_f, as the paper's does. Needs 'Overlap repulsion = "
          "false'.");
        prm.declare_entry(
          "Contact detection",
          "shared node",
          Patterns::Selection("shared node|gap"),
          "Where two grains touch: 'shared node' corrects every node both "
          "footprints share where they approach, Eq. (49) (the paper); "
          "'gap' only those where the grains' material is also less than "
          "one cell apart along the normal, measured from the mass-weighted "
          "mean positions of each grain's points in the node's support "
          "(grains one cell apart, whose footprints already overlap, then "
          "do not collide early).");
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
        prm.declare_entry("Bond strength",
                          "0",
                          Patterns::Double(0),
                          "Bond strength sigma_bond (Pa) of grains whose pair "
                          "of materials is not listed in 'Bond strengths'. "
                          "Grains of a pair with sigma_bond > 0 that touch at "
                          "the start are bonded: they move together until "
                          "the normal traction n.sigma.n at a shared node "
                          "reaches sigma_bond, Eq. (12), and then debond for "
                          "good. 0: no bonds.");
        prm.declare_entry("Bond strengths",
                          "",
                          Patterns::Anything(),
                          "Bond strengths of particular pairs of materials: "
                          "a comma separated list of "
                          "'material_a : material_b : sigma_bond' (Pa).");
      }
      prm.leave_subsection();
    }


    void
    Contact::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      {
        volume_weighting      = prm.get_bool("Volume weighting");
        overlap_repulsion     = prm.get_bool("Overlap repulsion");
        volume_weighting_time = prm.get_double("Volume weighting time");
        require(volume_weighting_time == 0 || !overlap_repulsion,
                "Contact/Volume weighting time",
                prm.get("Volume weighting time"),
                "a relaxation time needs 'Overlap repulsion = false' (V_f "
                "limited to 1).");
        detection             = prm.get("Contact detection") == "gap" ?
                                  ContactDetection::gap :
                                  ContactDetection::shared_node;
        default_friction      = prm.get_double("Friction coefficient");
        friction_list         = prm.get("Friction coefficients");
        default_bond_strength = prm.get_double("Bond strength");
        bond_strength_list    = prm.get("Bond strengths");
      }
      prm.leave_subsection();
    }


    namespace
    {
      /**
       * A symmetric table over pairs of materials: @p default_value, with
       * the pairs listed in @p list ('a : b : value', comma separated)
       * replaced; @p entry names the parameter in errors.
       */
      std::vector<std::vector<double>>
      material_pair_table(const Materials   &materials,
                          const double       default_value,
                          const std::string &list,
                          const std::string &entry,
                          const std::string &value_name)
      {
        const unsigned int               n = materials.materials.size();
        std::vector<std::vector<double>> table(
          n, std::vector<double>(n, default_value));
        for (const std::string &item : Utilities::split_string_list(list, ','))
          {
            const std::vector<std::string> parts =
              Utilities::split_string_list(item, ':');
            require(parts.size() == 3,
                    entry,
                    item,
                    "each item must read 'material_a : material_b : " +
                      value_name + "'.");
            const unsigned int a     = materials.index(parts[0], entry);
            const unsigned int b     = materials.index(parts[1], entry);
            double             value = -1;
            try
              {
                value = Utilities::string_to_double(parts[2]);
              }
            catch (...)
              {}
            require(value >= 0,
                    entry,
                    item,
                    value_name + " must be a number >= 0.");
            table[a][b] = table[b][a] = value;
          }
        return table;
      }
    } // namespace


    void
    Contact::resolve(const Materials &materials)
    {
      friction      = material_pair_table(materials,
                                     default_friction,
                                     friction_list,
                                     "Contact/Friction coefficients",
                                     "mu");
      bond_strength = material_pair_table(materials,
                                          default_bond_strength,
                                          bond_strength_list,
                                          "Contact/Bond strengths",
                                          "sigma_bond");
    }


    bool
    Contact::bonding() const
    {
      for (const auto &row : bond_strength)
        for (const double s : row)
          if (s > 0)
            return true;
      return false;
    }
  } // namespace parameters
} // namespace gmpm
