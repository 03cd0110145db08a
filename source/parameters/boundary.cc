#include <gmpm/parameters/boundary.h>

namespace gmpm
{
  namespace parameters
  {
    template <int dim>
    std::string
    Boundary<dim>::side_name(const unsigned int side)
    {
      static const char *names[] = {
        "Left", "Right", "Bottom", "Top", "Front", "Back"};
      return names[side];
    }


    template <int dim>
    void
    Boundary<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary");
      {
        for (unsigned int side = 0; side < 2 * dim; ++side)
          prm.declare_entry(side_name(side),
                            "wall",
                            Patterns::Selection("wall|open"),
                            "Side " + side_name(side) +
                              " (normal along coordinate " +
                              std::to_string(side / 2) +
                              "): wall = rigid frictionless wall at rest "
                              "(contact with the wall, Eqs. (49)-(51)); open "
                              "= material crossing it leaves the run.");
        prm.declare_entry("Wall friction coefficient",
                          "0",
                          Patterns::Double(0),
                          "Coulomb friction coefficient mu (-) between "
                          "grains and walls, Eqs. (52)-(54) with the wall "
                          "as the other body.");
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    Boundary<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary");
      {
        for (unsigned int side = 0; side < 2 * dim; ++side)
          sides[side] = prm.get(side_name(side)) == "wall" ?
                          BoundaryType::wall :
                          BoundaryType::open;
        wall_friction = prm.get_double("Wall friction coefficient");
      }
      prm.leave_subsection();
    }


    template struct Boundary<2>;
    template struct Boundary<3>;
  } // namespace parameters
} // namespace gmpm
