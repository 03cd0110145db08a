#ifndef gmpm_grains_packings_h
#define gmpm_grains_packings_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /** A disk (ball in 3D) of a grain set. */
  template <int dim>
  struct Disk
  {
    Point<dim> center;
    double     radius;
    /** Empty: the grain set's material. */
    std::string    material;
    Tensor<1, dim> velocity;
  };

  /**
   * Monodisperse hexagonal packing (2D): rows of disks of @p radius, centre
   * spacing 2 radius + @p gap, rows 60 degrees apart, the first disk of the
   * first row in the lower left corner of the box [@p lower, @p upper];
   * every row holds as many disks as fit in the box, odd rows shifted by
   * half a spacing. Disks touch when @p gap = 0. With @p columns the same
   * is done with columns along y in place of rows along x. With
   * @p periodic_rows a row wraps around the box (whose length along the
   * rows must then be a multiple of the spacing): it holds length / spacing
   * disks, and a shifted row's last disk is centred on the lower side,
   * continuing across a periodic boundary.
   */
  std::vector<Disk<2>>
  hexagonal_packing(const Point<2> &lower,
                    const Point<2> &upper,
                    const double    radius,
                    const double    gap,
                    const bool      columns       = false,
                    const bool      periodic_rows = false);

  /**
   * Random polydisperse packing by sequential addition: radii uniform in
   * [@p min_radius, @p max_radius], centres uniform such that the disk lies
   * in [@p lower, @p upper], accepted when at least @p gap from every
   * earlier disk; stops at @p count disks or when the disks cover
   * @p fill of the box (whichever comes first; 0 disables either). Random
   * numbers come from std::mt19937 with @p seed, so a seed gives the same
   * packing on every machine. Throws if 10^4 attempts in a row fail.
   */
  template <int dim>
  std::vector<Disk<dim>>
  random_packing(const Point<dim>  &lower,
                 const Point<dim>  &upper,
                 const double       min_radius,
                 const double       max_radius,
                 const unsigned int count,
                 const double       fill,
                 const double       gap,
                 const unsigned int seed);

  /**
   * Disks from a CSV file, one per line: x, y[, z], radius, material,
   * v_x, v_y[, v_z]; lines starting with '#' and a first line naming the
   * columns are skipped. Throws naming the file and line on bad input.
   */
  template <int dim>
  std::vector<Disk<dim>>
  read_disks(const std::string &file_name);
} // namespace gmpm

#endif
