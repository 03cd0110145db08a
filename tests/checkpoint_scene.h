#ifndef gmpm_tests_checkpoint_scene_h
#define gmpm_tests_checkpoint_scene_h

// The scene and file helpers of the checkpoint tests: an elastic box on the
// floor bonded to a von Mises plastic box, a disk thrown at them (friction
// 0.3) and a piston following it, under gravity, so that the state holds
// contact, bonds (one breaks after the middle of the run), plastic strain,
// a driven grain and footprint rebuilds.

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "statistics_table.h"
#include "tests.h"

/** The scene writing to @p directory with the entries @p extra (whole
 *  subsections) added; the run ends at @p end_time (s). */
inline std::string
checkpoint_scene(const std::string &directory,
                 const bool         implicit,
                 const std::string &extra    = "",
                 const double       end_time = 3e-4)
{
  std::ostringstream text;
  text << R"(set Dimension = 2
subsection Geometry
  set Lower corner    = 0, 0
  set Upper corner    = 0.02, 0.02
  set Number of cells = 40, 40
end
subsection Materials
  set Number of materials = 2
  subsection Material 1
    set Name              = elastic
    set Density           = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus   = 1e7
    set Poisson's ratio   = 0.3
  end
  subsection Material 2
    set Name              = plastic
    set Model             = elastic plastic
    set Density           = 1000
    set Elastic constants = Young and Poisson
    set Young's modulus   = 1e7
    set Poisson's ratio   = 0.3
    set Yield stress      = 1e5
  end
end
subsection Grains
  set Number of grains = 4
  subsection Grain 1
    set Shape        = box
    set Lower corner = 0.002, 0
    set Upper corner = 0.018, 0.005
    set Material     = elastic
  end
  subsection Grain 2
    set Shape        = box
    set Lower corner = 0.002, 0.005
    set Upper corner = 0.018, 0.009
    set Material     = plastic
  end
  subsection Grain 3
    set Center   = 0.01, 0.0125
    set Radius   = 0.0025
    set Material = elastic
    set Velocity = 0.5, -5
  end
  subsection Grain 4
    set Shape               = box
    set Lower corner        = 0, 0.016
    set Upper corner        = 0.02, 0.017
    set Material            = elastic
    set Prescribed velocity = 0; -6
  end
end
subsection Time integration
  set Integrator = )"
       << (implicit ? "implicit" : "explicit") << R"(
  set End time   = )"
       << end_time << R"(
  set Gravity    = 0, -9.81
end
subsection Implicit solver
  set Maximum time step factor        = 5
  set Maximum Newton iterations       = 10
  set Maximum linear iterations       = 10
  set Characteristic velocity         = 5
  set Preconditioner rebuild interval = 3
end
subsection Boundary
  set Left   = wall
  set Right  = wall
  set Bottom = wall
  set Top    = wall
end
subsection Contact
  set Friction coefficient = 0.3
  set Bond strength        = 1e4
end
subsection Output
  set Directory              = )"
       << directory << R"(
  set Output interval        = 5e-5
  set Write grain statistics = true
  set Statistics precision   = 17
  set Progress interval      = 0
end
)" << extra;
  return text.str();
}

/** The text of file @p name (rank 0; empty elsewhere). */
inline std::string
file_text(const std::string &name)
{
  std::ifstream      in(name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/** Copy directory @p from to @p to, replacing it (rank 0). */
inline void
copy_directory(const std::string &from, const std::string &to)
{
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::filesystem::remove_all(to);
      std::filesystem::copy(from, to);
    }
  MPI_Barrier(MPI_COMM_WORLD);
}

/** The checkpoints of @p directory, oldest first (every rank). */
inline std::vector<std::string>
checkpoints(const std::string &directory)
{
  std::vector<std::string> found;
  for (const auto &entry : std::filesystem::directory_iterator(directory))
    if (std::regex_match(entry.path().filename().string(),
                         std::regex(R"(checkpoint-\d+\.h5)")))
      found.push_back(entry.path().string());
  std::sort(found.begin(), found.end());
  return found;
}

/** The DataSet lines of a .pvd file (the frames and their times). */
inline std::string
pvd_frames(const std::string &name)
{
  std::istringstream in(file_text(name));
  std::string        frames;
  for (std::string line; std::getline(in, line);)
    if (line.find("<DataSet") != std::string::npos)
      frames += line + "\n";
  return frames;
}

/**
 * The largest |a - b| / (|a|_max + floor) over the columns of two
 * statistics tables with the same rows (floor absorbs columns that are
 * round-off, e.g. a momentum of 1e-16); 1e300 if the tables differ in
 * shape.
 */
inline double
max_relative_difference(const StatisticsTable &a,
                        const StatisticsTable &b,
                        const double           floor)
{
  if (a.size() != b.size() || a.column_names() != b.column_names())
    return 1e300;
  double largest = 0;
  for (const std::string &name : a.column_names())
    {
      const std::vector<double> x = a.column(name), y = b.column(name);
      double                    scale = 0, difference = 0;
      for (unsigned int r = 0; r < x.size(); ++r)
        {
          scale      = std::max(scale, std::abs(x[r]));
          difference = std::max(difference, std::abs(x[r] - y[r]));
        }
      largest = std::max(largest, difference / (scale + floor));
    }
  return largest;
}

#endif
