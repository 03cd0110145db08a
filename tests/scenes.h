#ifndef gmpm_tests_scenes_h
#define gmpm_tests_scenes_h

// Scenes shared by several tests.

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests.h"

/**
 * The 'set' lines of @p defaults whose entry @p overrides does not set,
 * then @p overrides: gmpm refuses an entry set twice.
 */
inline std::string
merged_entries(const std::string &defaults, const std::string &overrides)
{
  const auto name = [](const std::string &line) {
    std::istringstream words(line.substr(0, line.find('=')));
    std::string        word, result;
    words >> word; // "set"
    while (words >> word)
      result += word + " ";
    return result;
  };
  std::set<std::string> overridden;
  std::istringstream    over(overrides);
  for (std::string line; std::getline(over, line);)
    overridden.insert(name(line));
  std::string        merged;
  std::istringstream in(defaults);
  for (std::string line; std::getline(in, line);)
    if (overridden.count(name(line)) == 0)
      merged += line + "\n";
  return merged + overrides;
}

/**
 * A "Materials" subsection with one linear elastic material @p name of
 * density 1000 kg/m^3, Young's modulus @p youngs_modulus (Pa) and Poisson's
 * ratio 0.3.
 */
inline std::string
elastic_material(const std::string &name, const std::string &youngs_modulus)
{
  return R"(
subsection Materials
  subsection Material 1
    set Name = )" +
         name + R"(
    set Density = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus = )" +
         youngs_modulus + R"(
    set Poisson's ratio = 0.3
  end
end
)";
}


/**
 * An "Output" subsection writing to @p directory without progress lines,
 * with the extra entries @p extra.
 */
inline std::string
output_section(const std::string &directory, const std::string &extra = "")
{
  return R"(
subsection Output
  set Directory = )" +
         directory + R"(
  set Progress interval = 0
)" + extra +
         R"(end
)";
}


/**
 * Write the rebounding grain of Section 8.3 (as prm/rebounding_grain.prm:
 * HMX disk of radius 4.5 dx at -100 m/s between rigid walls on 17 x 17
 * cells, or @p cells x @p cells of the same domain; or at @p velocity) to
 * @p name, output to @p directory, with the extra entries
 * @p time_integration and @p material in those subsections (entries of
 * @p material replace the scene's) and the extra subsections
 * @p subsections; the stress diagnostics are written.
 */
inline void
write_rebounding_grain(const std::string &name,
                       const std::string &directory,
                       const std::string &time_integration,
                       const std::string &subsections = "",
                       const std::string &material    = "",
                       const std::string &cells       = "17",
                       const std::string &velocity    = "-100, 0")
{
  write_file(name,
             R"(
subsection Geometry
  set Upper corner = 1.38006e-4, 1.38006e-4
  set Number of cells = )" +
               cells + ", " + cells + R"(
end
subsection Materials
  subsection Material 1
)" +
               merged_entries("    set Name = HMX\n"
                              "    set Density = 1900\n"
                              "    set Bulk modulus = 11.36e9\n"
                              "    set Shear modulus = 7.48e9\n",
                              material) +
               R"(
  end
end
subsection Grains
  subsection Grain 1
    set Center = 6.0885e-5, 6.9003e-5
    set Radius = 3.6531e-5
    set Material = HMX
    set Velocity = )" +
               velocity + R"(
  end
end
subsection Time integration
)" + time_integration +
               R"(
end
)" + subsections +
               R"(
subsection Output
  set Directory = )" +
               directory + R"(
  set Progress interval = 0
  set Write stress diagnostics = true
end
)");
}

/**
 * Write an elastic block (1 m x 1 m, E = 10 MPa, nu = 0.3, rho = 1000
 * kg/m^3, 8 x 8 cells of 0.125 m, 4 points per cell) resting on the bottom
 * wall of a 1.5 m x 1.25 m box, released at rest under gravity g = -0.1
 * m/s^2, to @p name: it sags by about rho g H / E = 10 um and oscillates
 * about that state. The points move by 1e-4 of a cell (the shape functions
 * at the start of a step stay accurate to that order) and the block never
 * leaves the wall: a smooth, nearly linear problem for time-convergence
 * studies. Newton is converged tightly (tol 1e-8 of V_char = 1e-3 m/s).
 * @p time_integration and @p implicit_solver are extra entries.
 */
inline void
write_settling_block(const std::string &name,
                     const std::string &directory,
                     const std::string &time_integration,
                     const std::string &implicit_solver)
{
  write_file(name,
             R"(
subsection Geometry
  set Upper corner = 1.5, 1.25
  set Number of cells = 12, 10
end
subsection Materials
  subsection Material 1
    set Name = block
    set Density = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus = 10e6
    set Poisson's ratio = 0.3
  end
end
subsection Grains
  set Points per cell = 2
  subsection Grain 1
    set Shape = box
    set Lower corner = 0.25, 0
    set Upper corner = 1.25, 1
    set Material = block
  end
end
subsection Time integration
  set Gravity = 0, -0.1
)" + time_integration +
               R"(
end
subsection Implicit solver
  set Characteristic velocity = 1e-3
  set Tolerance = 1e-8
  set Preconditioner = weighted Jacobi
)" + implicit_solver +
               R"(
end
subsection Output
  set Directory = )" +
               directory + R"(
  set Progress interval = 0
end
)");
}

/**
 * A soft block (E = 10 MPa, 1 m x 1 m) under a plate 1000 x stiffer (1 m x
 * 0.1 m) bonded to it by a bond that never breaks, on a sticking floor
 * under gravity, in a 1.2 m x 1.2 m domain of @p n x @p n cells: the
 * stiffness contrast of benchmarks/stiff_plate.prm.
 */
inline std::string
bonded_plate_scene(const unsigned int n)
{
  return R"(
set Dimension = 2
subsection Geometry
  set Upper corner    = 1.2, 1.2
  set Number of cells = )" +
         std::to_string(n) + ", " + std::to_string(n) + R"(
end
subsection Materials
  set Number of materials = 2
  subsection Material 1
    set Name              = block
    set Density           = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus   = 10e6
    set Poisson's ratio   = 0.3
  end
  subsection Material 2
    set Name              = plate
    set Density           = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus   = 10e9
    set Poisson's ratio   = 0.3
  end
end
subsection Grains
  set Number of grains = 2
  set Points per cell  = 2
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0.1, 0
    set Upper corner = 1.1, 1
    set Material     = block
  end
  subsection Grain 2
    set Shape        = box
    set Lower corner = 0.1, 1
    set Upper corner = 1.1, 1.1
    set Material     = plate
  end
end
subsection Contact
  set Bond strength = 1e12
end
subsection Time integration
  set Gravity = 0, -10
end
subsection Boundary
  set Bottom = wall
  set Wall friction coefficient = 10
end
)";
}


/**
 * Two elastic blocks (material "block", not included) of 2D moving towards
 * each other at 0.5 m/s across a periodic side, with friction 0.3 between
 * them and 0.5 on the floor, under gravity; 20 implicit steps of at most
 * 10 dt_exp.
 */
inline std::string
periodic_blocks_scene()
{
  return R"(
set Dimension = 2
subsection Geometry
  set Upper corner    = 1.0, 1.1
  set Number of cells = 32, 35
end
subsection Grains
  set Number of grains = 2
  set Points per cell  = 2
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0, 0
    set Upper corner = 0.5, 0.5
    set Material     = block
    set Velocity     = 0.5, 0
  end
  subsection Grain 2
    set Shape        = box
    set Lower corner = 0.5, 0
    set Upper corner = 1, 0.3
    set Material     = block
    set Velocity     = -0.5, 0
  end
end
subsection Time integration
  set Maximum number of steps = 20
  set Gravity = 0, -10
end
subsection Implicit solver
  set Maximum time step factor = 10
end
subsection Contact
  set Friction coefficient = 0.3
end
subsection Boundary
  set Bottom = wall
  set Left   = periodic
  set Right  = periodic
  set Wall friction coefficient = 0.5
end
)";
}


#endif
