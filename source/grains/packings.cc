#include <gmpm/grains/packings.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <fstream>
#include <random>
#include <utility>

namespace gmpm
{
  std::vector<Disk<2>>
  hexagonal_packing(const Point<2> &lower,
                    const Point<2> &upper,
                    const double    radius,
                    const double    gap,
                    const bool      columns,
                    const bool      periodic_rows)
  {
    if (columns)
      {
        std::vector<Disk<2>> disks =
          hexagonal_packing(Point<2>(lower[1], lower[0]),
                            Point<2>(upper[1], upper[0]),
                            radius,
                            gap,
                            false,
                            periodic_rows);
        for (Disk<2> &disk : disks)
          std::swap(disk.center[0], disk.center[1]);
        return disks;
      }

    const double         spacing   = 2 * radius + gap;
    const double         row_gap   = spacing * std::sqrt(3.) / 2;
    const double         length    = upper[0] - lower[0];
    const double         tolerance = 1e-9 * spacing;
    std::vector<Disk<2>> disks;
    for (unsigned int row = 0;
         lower[1] + 2 * radius + row * row_gap <= upper[1] + tolerance;
         ++row)
      {
        const double y     = lower[1] + radius + row * row_gap;
        const double first = lower[0] + radius + (row % 2) * spacing / 2;
        if (periodic_rows)
          {
            const unsigned int n =
              static_cast<unsigned int>(length / spacing + 1e-9);
            for (unsigned int i = 0; i < n; ++i)
              {
                double x = first + i * spacing;
                if (x >= upper[0] - tolerance)
                  x -= length;
                disks.push_back({Point<2>(x, y), radius, "", {}});
              }
          }
        else
          for (double x = first; x + radius <= upper[0] + tolerance;
               x += spacing)
            disks.push_back({Point<2>(x, y), radius, "", {}});
      }
    return disks;
  }


  template <int dim>
  std::vector<Disk<dim>>
  random_packing(const Point<dim>  &lower,
                 const Point<dim>  &upper,
                 const double       min_radius,
                 const double       max_radius,
                 const unsigned int count,
                 const double       fill,
                 const double       gap,
                 const unsigned int seed)
  {
    std::mt19937 random(seed);
    // Uniform in [0, 1) from the 32-bit output, the same everywhere.
    auto uniform = [&random]() { return random() / 4294967296.; };

    double box_volume = 1;
    for (unsigned int d = 0; d < dim; ++d)
      box_volume *= upper[d] - lower[d];
    const double ball = dim == 2 ? M_PI : 4. * M_PI / 3.;

    std::vector<Disk<dim>> disks;
    double                 covered  = 0;
    unsigned int           failures = 0;
    while ((count == 0 || disks.size() < count) &&
           (fill == 0 || covered < fill * box_volume))
      {
        Disk<dim> disk;
        disk.radius = min_radius + (max_radius - min_radius) * uniform();
        for (unsigned int d = 0; d < dim; ++d)
          disk.center[d] = lower[d] + disk.radius +
                           (upper[d] - lower[d] - 2 * disk.radius) * uniform();
        bool free = true;
        for (const Disk<dim> &other : disks)
          if (disk.center.distance(other.center) <
              disk.radius + other.radius + gap)
            {
              free = false;
              break;
            }
        if (!free)
          {
            AssertThrow(++failures < 10000,
                        ExcMessage(
                          "random packing: after " +
                          std::to_string(disks.size()) +
                          " disks, 10000 attempts in a row to place "
                          "another failed; ask for fewer disks, a smaller "
                          "fill fraction or smaller radii."));
            continue;
          }
        failures = 0;
        covered += ball * std::pow(disk.radius, dim);
        disks.push_back(disk);
      }
    return disks;
  }


  template <int dim>
  std::vector<Disk<dim>>
  read_disks(const std::string &file_name)
  {
    std::ifstream in(file_name);
    AssertThrow(in,
                ExcMessage("Grains/Grain set/File: cannot open '" + file_name +
                           "'."));
    std::vector<Disk<dim>> disks;
    std::string            line;
    for (unsigned int number = 1; std::getline(in, line); ++number)
      {
        line = Utilities::trim(line);
        if (line.empty() || line[0] == '#')
          continue;
        const std::vector<std::string> fields =
          Utilities::split_string_list(line, ',');
        const std::string where = "Grains/Grain set/File: '" + file_name +
                                  "', line " + std::to_string(number) + " ('" +
                                  line + "'): ";
        AssertThrow(fields.size() == 2 * dim + 2,
                    ExcMessage(
                      where + "expected " + std::to_string(2 * dim + 2) +
                      " comma separated fields: x, y" +
                      (dim == 3 ? ", z" : "") + ", radius, material, v_x, v_y" +
                      (dim == 3 ? ", v_z" : "") + "."));
        std::vector<double> numbers;
        try
          {
            for (unsigned int i = 0; i < fields.size(); ++i)
              if (i != dim + 1)
                numbers.push_back(Utilities::string_to_double(fields[i]));
          }
        catch (...)
          {
            // A header naming the columns.
            if (disks.empty() && number == 1)
              continue;
            AssertThrow(false, ExcMessage(where + "a field is not a number."));
          }
        for (const double value : numbers)
          AssertThrow(std::isfinite(value),
                      ExcMessage(where + "every position, radius and velocity "
                                         "must be a finite number."));
        Disk<dim> disk;
        for (unsigned int d = 0; d < dim; ++d)
          {
            disk.center[d]   = numbers[d];
            disk.velocity[d] = numbers[dim + 1 + d];
          }
        disk.radius   = numbers[dim];
        disk.material = fields[dim + 1];
        AssertThrow(disk.radius > 0,
                    ExcMessage(where + "the radius must be > 0."));
        disks.push_back(disk);
      }
    return disks;
  }


  template std::vector<Disk<2>>
  random_packing(const Point<2> &,
                 const Point<2> &,
                 double,
                 double,
                 unsigned int,
                 double,
                 double,
                 unsigned int);
  template std::vector<Disk<3>>
  random_packing(const Point<3> &,
                 const Point<3> &,
                 double,
                 double,
                 unsigned int,
                 double,
                 double,
                 unsigned int);
  template std::vector<Disk<2>>
  read_disks(const std::string &);
  template std::vector<Disk<3>>
  read_disks(const std::string &);
} // namespace gmpm
