#ifndef gmpm_diagnostics_stress_diagnostics_h
#define gmpm_diagnostics_stress_diagnostics_h

#include <gmpm/materials/material_model.h>
#include <gmpm/particles/material_points.h>

#include <deal.II/base/mpi.h>

#include <boost/serialization/vector.hpp>
#include <memory>
#include <string>
#include <vector>

namespace gmpm
{
  /** The stress measures of one material point (Section 8.4-8.5). */
  struct PointStress
  {
    /** In-plane (x-y) principal stresses, sigma_1 >= sigma_2 (Pa). */
    double sigma_1;
    double sigma_2;
    /** sigma_1 - sigma_2 >= 0, the photoelastic quantity (Pa). */
    double difference;
    /** Von Mises stress sqrt(3/2) |s| of the full stress (Pa). */
    double von_mises;
    /** Equivalent plastic strain eps_p (-). */
    double plastic_strain;
    /** The stress with sigma_zz of plane strain in 2D (Pa). */
    SymmetricTensor<2, 3> full;
  };

  /**
   * sigma_1 - sigma_2 of the in-plane (x-y) stress, the diameter of its
   * Mohr circle. The in-plane components of MaterialModel::full_stress are
   * the stored stress, so no material model is needed.
   */
  template <int dim>
  double
  in_plane_stress_difference(const SymmetricTensor<2, dim> &stress);

  /** The stress measures of the point with @p properties. */
  template <int dim>
  PointStress
  point_stress(const ArrayView<const double> &properties,
               const MaterialModel<dim>      &model);

  /** Photoelastic fringe value F_r of Eq. (126). */
  double
  fringe_value(const double difference,
               const double max_difference,
               const double fringe_order);

  /**
   * Distribution of sigma_1 - sigma_2 over the grains' area (volume in 3D),
   * Fig. 15: each point adds its volume V_p to the bin of its stress
   * difference. Also the volume-weighted mean, the maximum and the area
   * above a threshold, all exact (not binned).
   */
  class StressHistogram
  {
  public:
    /** @p n_bins equal bins on [0, @p maximum] (Pa), @p threshold (Pa). */
    StressHistogram(const unsigned int n_bins,
                    const double       maximum,
                    const double       threshold);

    /** A point with stress difference @p difference and volume @p volume. */
    void
    add(const double difference, const double volume);

    /** Add another histogram with the same bins (accumulation in time). */
    void
    add(const StressHistogram &other);

    /** Replace every rank's partial sums by the global ones. Collective. */
    void
    sum_over(const MPI_Comm communicator);

    /** Volume-weighted mean of sigma_1 - sigma_2 (Pa); 0 if empty. */
    double
    mean() const;

    /** Largest sigma_1 - sigma_2 (Pa). */
    double
    maximum() const;

    /** Fraction of the area with sigma_1 - sigma_2 > threshold (-). */
    double
    fraction_above_threshold() const;

    /** Frames summed into this histogram. */
    unsigned int
    n_frames() const;

    /**
     * Write the CSV table "lower_Pa,upper_Pa,area_fraction", one row per
     * bin and one for the overflow (upper bound inf), and the side file
     * side_file(filename, "_summary.txt") with @p description and
     * "key = value" lines: frames, grain_area, mean_Pa, maximum_Pa,
     * threshold_Pa, fraction_above_threshold. Rank 0 writes (the table to
     * a temporary file renamed when complete).
     */
    void
    write(const std::string &filename,
          const std::string &description,
          const MPI_Comm     communicator) const;

    /** Every bin and sum (checkpoints). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &bin_width &threshold &area &overflow_area &total_area
        &weighted_difference &area_above_threshold &max_difference &frames;
    }

  private:
    double              bin_width;
    double              threshold;
    std::vector<double> area;
    double              overflow_area;
    double              total_area;
    double              weighted_difference;
    double              area_above_threshold;
    double              max_difference;
    unsigned int        frames;
  };

  /**
   * The histogram of the points now, summed over ranks: one pass over the
   * points' stored stress, no material model (it is evaluated with every
   * statistics row). Collective.
   */
  template <int dim>
  StressHistogram
  measure_stress_histogram(const MaterialPoints<dim> &points,
                           const unsigned int         n_bins,
                           const double               maximum,
                           const double               threshold);
} // namespace gmpm

#endif
