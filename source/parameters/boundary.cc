#include <gmpm/parameters/boundary.h>
#include <gmpm/parameters/pattern_tools.h>

#include <deal.II/base/function_parser.h>

#include <cmath>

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
          {
            prm.declare_entry(
              side_name(side),
              "wall",
              Patterns::Selection("wall|clamped|attached wall|open|periodic"),
              "Side " + side_name(side) + " (normal along coordinate " +
                std::to_string(side / 2) +
                "): wall = rigid wall moving with '" + side_name(side) +
                " wall velocity': contact with the wall stops a grain's "
                "approach, lets it leave freely and applies the wall "
                "friction, Eqs. (49)-(54); clamped = a no-slip wall: the "
                "grain nodes on it move with the wall's velocity, in every "
                "direction and whether the grain approaches or leaves (a "
                "clamped support; the grain deforms freely elsewhere); "
                "attached wall = the grains with "
                "mass on its nodes at the start are attached to it: it "
                "carries them as rigid bodies with its velocity (other "
                "grains meet them by contact), and it is a wall for the "
                "rest; open = material crossing it "
                "leaves the run; periodic = joined to the opposite side, "
                "which must be periodic too: material leaving through one "
                "enters through the other with its state.");
            prm.declare_entry(
              side_name(side) + " wall velocity",
              dim == 2 ? "0; 0" : "0; 0; 0",
              Patterns::Anything(),
              "Velocity of the " + side_name(side) +
                " wall (m/s): one function of the time t (s) per "
                "component, separated by ';' (muparser syntax, pi "
                "known, e.g. "
                "'0; -10*min(t/1.2e-7, 1)' for a step to -10 m/s with a "
                "linear ramp of 0.12 us).");
          }
        prm.declare_entry("Wall friction coefficient",
                          "0",
                          Patterns::Double(0),
                          "Coulomb friction coefficient mu (-) between "
                          "grains and walls, Eqs. (52)-(54) with the wall "
                          "as the other body.");
        prm.declare_entry(
          "Wall contact detection",
          "shared node",
          Patterns::Selection("shared node|gap"),
          "Where a grain touches a wall side: 'shared node' corrects every "
          "grain node on the wall where the grain approaches it, Eq. (49) "
          "(the paper); 'gap' only those where the grain's material is also "
          "less than half a cell from the wall, measured from the "
          "mass-weighted mean position of its points in the node's support. "
          "Clamped sides hold every node.");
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
          {
            const std::string type = prm.get(side_name(side));
            sides[side]            = type == "wall"    ? BoundaryType::wall :
                                     type == "clamped" ? BoundaryType::clamped :
                                     type == "open"    ? BoundaryType::open :
                                     type == "periodic" ? BoundaryType::periodic :
                                                          BoundaryType::attached_wall;
            const std::string name = side_name(side) + " wall velocity";
            wall_velocity[side]    = prm.get(name);
            try
              {
                FunctionParser<1> f(dim);
                f.initialize("t", wall_velocity[side], function_constants());
                for (unsigned int d = 0; d < dim; ++d)
                  AssertThrow(std::isfinite(f.value(Point<1>(0.), d)),
                              ExcMessage("not finite at t = 0"));
              }
            catch (...)
              {
                require(false,
                        "Boundary/" + name,
                        wall_velocity[side],
                        "must be " + std::to_string(dim) +
                          " functions of t separated by ';', finite at "
                          "t = 0.");
              }
          }
        for (unsigned int d = 0; d < dim; ++d)
          require((sides[2 * d] == BoundaryType::periodic) ==
                    (sides[2 * d + 1] == BoundaryType::periodic),
                  "Boundary/" + side_name(2 * d + 1),
                  prm.get(side_name(2 * d + 1)),
                  "must be periodic exactly when '" + side_name(2 * d) +
                    "' is (it is '" + prm.get(side_name(2 * d)) + "').");
        wall_friction  = prm.get_double("Wall friction coefficient");
        wall_detection = prm.get("Wall contact detection") == "gap" ?
                           ContactDetection::gap :
                           ContactDetection::shared_node;
      }
      prm.leave_subsection();
    }


    template <int dim>
    std::array<bool, dim>
    Boundary<dim>::periodic_directions() const
    {
      std::array<bool, dim> periodic;
      for (unsigned int d = 0; d < dim; ++d)
        periodic[d] = sides[2 * d] == BoundaryType::periodic;
      return periodic;
    }


    template <int dim>
    bool
    Boundary<dim>::is_wall(const unsigned int side) const
    {
      return sides[side] != BoundaryType::open &&
             sides[side] != BoundaryType::periodic;
    }


    template <int dim>
    std::array<bool, 2 * dim>
    Boundary<dim>::wall_sides() const
    {
      std::array<bool, 2 * dim> walls;
      for (unsigned int side = 0; side < 2 * dim; ++side)
        walls[side] = is_wall(side);
      return walls;
    }


    template <int dim>
    std::vector<Tensor<1, dim>>
    periodic_shifts(const Tensor<1, dim>        &lengths,
                    const std::array<bool, dim> &periodic)
    {
      std::vector<Tensor<1, dim>> shifts(1);
      for (unsigned int d = 0; d < dim; ++d)
        if (periodic[d])
          {
            const unsigned int n = shifts.size();
            for (unsigned int i = 0; i < n; ++i)
              for (const double sign : {-1., 1.})
                {
                  Tensor<1, dim> shift = shifts[i];
                  shift[d] += sign * lengths[d];
                  shifts.push_back(shift);
                }
          }
      return shifts;
    }


    template std::vector<Tensor<1, 2>>
    periodic_shifts<2>(const Tensor<1, 2> &, const std::array<bool, 2> &);
    template std::vector<Tensor<1, 3>>
    periodic_shifts<3>(const Tensor<1, 3> &, const std::array<bool, 3> &);
    template struct Boundary<2>;
    template struct Boundary<3>;
  } // namespace parameters
} // namespace gmpm
