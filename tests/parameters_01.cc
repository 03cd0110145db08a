// Bad input stops a run before anything is written, with a message that
// names the parameter and its value: an unknown entry, a value outside its
// pattern, unphysical material constants, a grain outside the domain, two
// overlapping grains, zero points per cell, an end time <= 0, an unknown
// material name, a grain too small to hold a point, uGIMP shape functions
// across periodic sides.

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/simulator/simulator.h>

#include <filesystem>
#include <sstream>

#include "tests.h"

namespace
{
  const std::string valid = R"(
subsection Geometry
  set Upper corner = 1, 1
  set Number of cells = 10, 10
end
subsection Materials
  subsection Material 1
    set Name = rock
    set Density = 2000
  end
end
subsection Grains
  set Number of grains = 2
  subsection Grain 1
    set Center = 0.3, 0.5
    set Radius = 0.15
    set Material = rock
  end
  subsection Grain 2
    set Center = 0.7, 0.5
    set Radius = 0.15
    set Material = rock
  end
end
subsection Time integration
  set End time = 0.1
end
subsection Output
  set Directory = parameters_01_output
end
)";

  /** @p valid with the line starting with @p key replaced by @p line. */
  std::string
  with(const std::string &key, const std::string &line, unsigned int nth = 1)
  {
    std::istringstream in(valid);
    std::string        text, l;
    unsigned int       seen = 0;
    while (std::getline(in, l))
      {
        if (l.find(key) != std::string::npos && ++seen == nth)
          l = line;
        text += l + "\n";
      }
    return text;
  }

  void
  run(const std::string &title, const std::string &text)
  {
    write_file("parameters_01.prm", text);
    deallog << title << ": ";
    try
      {
        gmpm::parameters::RunParameters<2> prm;
        prm.read("parameters_01.prm");
        gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
        deallog << "accepted" << std::endl;
      }
    catch (const ExceptionBase &e)
      {
        std::ostringstream message;
        e.print_info(message);
        std::string m = message.str();
        while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
          m.pop_back();
        deallog << "rejected:" << std::endl << m << std::endl;
      }
    deallog << "  output directory created: "
            << (std::filesystem::exists("parameters_01_output") ? "yes" : "no")
            << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  run("valid file", valid);
  std::filesystem::remove_all("parameters_01_output");
  run("unknown entry",
      with("set Number of cells", "  set Number of cels = 10, 10"));
  run("value outside its pattern",
      with("set Number of cells", "  set Number of cells = 10, -3"));
  run("density <= 0", with("set Density", "    set Density = -2000"));
  run("negative modulus",
      with("set Density",
           "    set Density = 2000\n    set Shear modulus = -1e9"));
  run("Poisson ratio >= 0.5",
      with("set Density",
           "    set Density = 2000\n    set Elastic constants = Young and "
           "Poisson\n    set Poisson's ratio = 0.5"));
  run("grain outside the domain",
      with("set Center = 0.7, 0.5", "    set Center = 0.9, 0.5"));
  run("overlapping grains",
      with("set Center = 0.7, 0.5", "    set Center = 0.5, 0.5"));
  run("zero points per cell",
      with("set Number of grains",
           "  set Number of grains = 2\n  set Points per cell = 0"));
  run("end time <= 0", with("set End time", "  set End time = 0"));
  run("unknown material",
      with("set Material = rock", "    set Material = sand", 2));
  run("grain without points",
      with("set Radius = 0.15", "    set Radius = 0.01"));
  run("theta < 1/2",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Theta = 0.4"));
  run("unknown preconditioner",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Preconditioner = multigrid"));
  run("geometric multigrid of one level",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Preconditioner = geometric multigrid\n  set Multigrid levels = 1"));
  run("probed Jacobian without an assembled one",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Krylov operator = probed Jacobian"));
  run("carry over with the probed Jacobian",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Preconditioner = incomplete LU\n  set Krylov operator = probed "
           "Jacobian\n  set Preconditioner on footprint change = carry over"));
  run("carry over with contact by iterate",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Preconditioner = direct\n  set Preconditioner coupling = contact "
           "by iterate\n  set Preconditioner on footprint change = carry "
           "over"));
  run("carry over with coarse particle levels",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Implicit solver\n  set "
           "Preconditioner = multilevel\n  set Preconditioner on footprint "
           "change = carry over"));
  run("uGIMP across periodic sides",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Boundary\n  set Left = "
           "periodic\n  set Right = periodic\nend\nsubsection Geometry\n"
           "  set Shape functions = uGIMP"));
  run("unknown shape functions",
      with("set Number of cells",
           "  set Number of cells = 10, 10\n  set Shape functions = GIMP"));
  run("elastic plastic without yield stress",
      with("set Density",
           "    set Density = 2000\n    set Model = elastic plastic\n    set "
           "Yield stress = 0"));
  run("binder without viscosity",
      with("set Density",
           "    set Density = 2000\n    set Model = viscoplastic binder\n    "
           "set Viscosity = 0"));
  run("negative hardening",
      with("set Density",
           "    set Density = 2000\n    set Model = elastic plastic\n    set "
           "Hardening modulus = -1e9"));
  run("fringe order 0",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Stress diagnostics\n  set "
           "Fringe order = 0"));
  run("accumulation window reversed",
      with("set End time",
           "  set End time = 0.1\nend\nsubsection Stress diagnostics\n  set "
           "Accumulation start = 2\n  set Accumulation end = 1"));
}
