// Grain sets: the hexagonal packing holds the expected rows and columns of
// touching disks inside its box; the random packing places the requested
// number of disks, or reaches the requested fill, without overlaps (at
// least the gap apart) and inside its box, the same for the same seed and
// different for another; a CSV file is read back exactly and a bad line is
// reported with its number. Through a .prm file, the set follows the
// listed grains.

#include <gmpm/grains/packings.h>
#include <gmpm/parameters/run_parameters.h>

#include <cmath>

#include "tests.h"

namespace
{
  template <int dim>
  double
  smallest_clearance(const std::vector<gmpm::Disk<dim>> &disks)
  {
    double clearance = 1e300;
    for (unsigned int i = 0; i < disks.size(); ++i)
      for (unsigned int j = 0; j < i; ++j)
        clearance = std::min(clearance,
                             disks[i].center.distance(disks[j].center) -
                               disks[i].radius - disks[j].radius);
    return clearance;
  }

  template <int dim>
  bool
  inside(const std::vector<gmpm::Disk<dim>> &disks,
         const Point<dim>                   &lower,
         const Point<dim>                   &upper)
  {
    for (const auto &disk : disks)
      for (unsigned int d = 0; d < dim; ++d)
        if (disk.center[d] - disk.radius < lower[d] - 1e-12 ||
            disk.center[d] + disk.radius > upper[d] + 1e-12)
          return false;
    return true;
  }

  template <int dim>
  double
  covered_fraction(const std::vector<gmpm::Disk<dim>> &disks,
                   const Point<dim>                   &lower,
                   const Point<dim>                   &upper)
  {
    double covered = 0, box = 1;
    for (const auto &disk : disks)
      covered += (dim == 2 ? M_PI : 4 * M_PI / 3) * std::pow(disk.radius, dim);
    for (unsigned int d = 0; d < dim; ++d)
      box *= upper[d] - lower[d];
    return covered / box;
  }
} // namespace


int
main()
{
  initlog();

  // 10 disk diameters wide, rows sqrt(3) r apart: 6 rows in 1.0 x 0.6, of
  // 10 and 9 disks: 57. As columns in 0.6 x 1.0: the same, transposed.
  {
    const Point<2> lower(0, 0), upper(1, 0.6);
    const auto     disks     = gmpm::hexagonal_packing(lower, upper, 0.05, 0);
    unsigned int   long_rows = 0;
    for (const auto &disk : disks)
      long_rows += std::abs(disk.center[0] - 0.05) < 1e-12;
    deallog << "hexagonal: " << disks.size() << " disks, " << long_rows
            << " rows starting at the left side" << std::endl;
    deallog << "hexagonal: disks touch, none overlap: "
            << check(std::abs(smallest_clearance(disks)) < 1e-12) << std::endl;
    deallog << "hexagonal: inside the box: "
            << check(inside(disks, lower, upper)) << std::endl;
    const auto transposed =
      gmpm::hexagonal_packing(Point<2>(0, 0), Point<2>(0.6, 1), 0.05, 0, true);
    bool same = transposed.size() == disks.size();
    for (unsigned int i = 0; i < disks.size() && same; ++i)
      same = transposed[i].center ==
             Point<2>(disks[i].center[1], disks[i].center[0]);
    deallog << "hexagonal columns: the rows transposed: " << check(same)
            << std::endl;
  }

  {
    const Point<2> lower(0, 0), upper(1, 1);
    const auto     a =
      gmpm::random_packing<2>(lower, upper, 0.02, 0.05, 100, 0, 0.005, 7);
    const auto b =
      gmpm::random_packing<2>(lower, upper, 0.02, 0.05, 100, 0, 0.005, 7);
    const auto c =
      gmpm::random_packing<2>(lower, upper, 0.02, 0.05, 100, 0, 0.005, 8);
    bool same = a.size() == b.size(), different = false;
    for (unsigned int i = 0; i < a.size() && same; ++i)
      same = a[i].center == b[i].center && a[i].radius == b[i].radius;
    for (unsigned int i = 0; i < std::min(a.size(), c.size()); ++i)
      different = different || !(a[i].center == c[i].center);
    bool radii = true;
    for (const auto &disk : a)
      radii = radii && disk.radius >= 0.02 && disk.radius <= 0.05;
    deallog << "random: " << a.size() << " of 100 disks" << std::endl;
    deallog << "random: clearance >= gap 0.005: "
            << check(smallest_clearance(a) >= 0.005) << std::endl;
    deallog << "random: inside the box, radii in range: "
            << check(inside(a, lower, upper) && radii) << std::endl;
    deallog << "random: same seed, same packing: " << check(same) << std::endl;
    deallog << "random: other seed, other packing: " << check(different)
            << std::endl;

    const auto f =
      gmpm::random_packing<2>(lower, upper, 0.02, 0.05, 0, 0.4, 0, 3);
    const double fraction = covered_fraction(f, lower, upper);
    deallog << "random to fill 0.4: reached, by less than one disk more: "
            << check(fraction >= 0.4 && fraction < 0.4 + M_PI * 0.05 * 0.05)
            << ", no overlaps: " << check(smallest_clearance(f) >= 0)
            << std::endl;

    const Point<3> lower3(0, 0, 0), upper3(1, 1, 1);
    const auto     balls =
      gmpm::random_packing<3>(lower3, upper3, 0.05, 0.1, 50, 0, 0, 1);
    deallog << "random 3D: " << balls.size() << " balls, no overlaps, inside: "
            << check(smallest_clearance(balls) >= 0 &&
                     inside(balls, lower3, upper3))
            << std::endl;
  }

  {
    std::ofstream("packings_01.csv")
      << "x, y, radius, material, vx, vy\n# a comment\n"
         "0.25, 0.5, 0.1, sand, 1, 0\n0.75, 0.5, 0.125, glass, 0, -2\n";
    const auto disks = gmpm::read_disks<2>("packings_01.csv");
    deallog << "csv: " << disks.size() << " disks, read back exactly: "
            << check(disks.size() == 2 &&
                     disks[1].center == Point<2>(0.75, 0.5) &&
                     disks[1].radius == 0.125 && disks[1].material == "glass" &&
                     disks[1].velocity[1] == -2 && disks[0].velocity[0] == 1)
            << std::endl;
    std::ofstream("packings_01_bad.csv") << "0.25, 0.5, 0.1, sand, 1\n";
    try
      {
        gmpm::read_disks<2>("packings_01_bad.csv");
        deallog << "csv: bad line accepted" << std::endl;
      }
    catch (const std::exception &e)
      {
        const std::string what = e.what();
        deallog << "csv: bad line reported with file and line number: "
                << check(what.find("packings_01_bad.csv', line 1") !=
                         std::string::npos)
                << std::endl;
      }
  }

  {
    std::ofstream("packings_01.prm") << R"(
subsection Geometry
  set Upper corner = 1, 0.7
end
subsection Grains
  set Number of grains = 1
  subsection Grain 1
    set Shape = box
    set Lower corner = 0, 0.6
    set Upper corner = 1, 0.7
  end
  subsection Grain set
    set Type = hexagonal packing
    set Upper corner = 1, 0.6
    set Radius = 0.05
    set Velocity = 0, -1
  end
end
)";
    gmpm::parameters::RunParameters<2> prm;
    prm.read("packings_01.prm");
    deallog << "prm: " << prm.grains.grains.size()
            << " grains, the listed box first: "
            << check(prm.grains.grains[0].shape == gmpm::GrainShape::box &&
                     prm.grains.grains[1].velocity[1] == -1)
            << std::endl;
  }
}
