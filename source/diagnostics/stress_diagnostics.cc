#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/io/collective_check.h>
#include <gmpm/io/statistics_file.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace gmpm
{
  template <int dim>
  double
  in_plane_stress_difference(const SymmetricTensor<2, dim> &stress)
  {
    const double half = 0.5 * (stress[0][0] - stress[1][1]);
    return 2 * std::sqrt(half * half + stress[0][1] * stress[0][1]);
  }


  template <int dim>
  PointStress
  point_stress(const ArrayView<const double> &properties,
               const MaterialModel<dim>      &model)
  {
    using PP        = PointProperties<dim>;
    const double *q = properties.data();
    const auto    state =
      make_array_view(q + PP::state, q + PP::state + model.n_state_variables());
    const SymmetricTensor<2, dim> stress = PP::get_tensor(q, PP::stress);
    const SymmetricTensor<2, 3>   full =
      model.full_stress(PP::get_tensor(q, PP::strain), stress, state);

    PointStress result;
    // In-plane principal stresses: centre +- radius of Mohr's circle.
    const double centre   = 0.5 * (full[0][0] + full[1][1]);
    result.difference     = in_plane_stress_difference(stress);
    result.sigma_1        = centre + 0.5 * result.difference;
    result.sigma_2        = centre - 0.5 * result.difference;
    result.von_mises      = std::sqrt(1.5) * deviator(full).norm();
    result.plastic_strain = model.equivalent_plastic_strain(state);
    result.full           = full;
    return result;
  }


  double
  fringe_value(const double difference,
               const double max_difference,
               const double fringe_order)
  {
    // Eq. (126); an unstressed body is one bright field.
    if (max_difference <= 0)
      return 1;
    return std::cos(2 * numbers::PI * fringe_order * difference /
                    max_difference);
  }


  StressHistogram::StressHistogram(const unsigned int n_bins,
                                   const double       maximum,
                                   const double       threshold)
    : bin_width(maximum / n_bins)
    , threshold(threshold)
    , area(n_bins, 0.)
    , overflow_area(0)
    , total_area(0)
    , weighted_difference(0)
    , area_above_threshold(0)
    , max_difference(0)
    , frames(1)
  {}


  void
  StressHistogram::add(const double difference, const double volume)
  {
    const double bin = std::floor(difference / bin_width);
    if (bin < area.size())
      area[static_cast<unsigned int>(bin)] += volume;
    else
      overflow_area += volume;
    total_area += volume;
    weighted_difference += volume * difference;
    if (difference > threshold)
      area_above_threshold += volume;
    max_difference = std::max(max_difference, difference);
  }


  void
  StressHistogram::add(const StressHistogram &other)
  {
    AssertThrow(other.area.size() == area.size() &&
                  other.bin_width == bin_width,
                ExcMessage("Stress histograms with different bins."));
    for (unsigned int b = 0; b < area.size(); ++b)
      area[b] += other.area[b];
    overflow_area += other.overflow_area;
    total_area += other.total_area;
    weighted_difference += other.weighted_difference;
    area_above_threshold += other.area_above_threshold;
    max_difference = std::max(max_difference, other.max_difference);
    frames += other.frames;
  }


  void
  StressHistogram::sum_over(const MPI_Comm communicator)
  {
    std::vector<double> sums = area;
    sums.push_back(overflow_area);
    sums.push_back(total_area);
    sums.push_back(weighted_difference);
    sums.push_back(area_above_threshold);
    Utilities::MPI::sum(sums, communicator, sums);
    std::copy(sums.begin(), sums.begin() + area.size(), area.begin());
    overflow_area        = sums[area.size()];
    total_area           = sums[area.size() + 1];
    weighted_difference  = sums[area.size() + 2];
    area_above_threshold = sums[area.size() + 3];
    max_difference       = Utilities::MPI::max(max_difference, communicator);
  }


  double
  StressHistogram::mean() const
  {
    return total_area > 0 ? weighted_difference / total_area : 0.;
  }


  double
  StressHistogram::maximum() const
  {
    return max_difference;
  }


  double
  StressHistogram::fraction_above_threshold() const
  {
    return total_area > 0 ? area_above_threshold / total_area : 0.;
  }


  unsigned int
  StressHistogram::n_frames() const
  {
    return frames;
  }


  void
  StressHistogram::write(const std::string &filename,
                         const std::string &description,
                         const MPI_Comm     communicator) const
  {
    std::string failure;
    if (Utilities::MPI::this_mpi_process(communicator) == 0)
      {
        const std::string summary = side_file(filename, "_summary.txt");
        {
          std::ofstream out(summary);
          out << std::setprecision(8)
              << "Volume-weighted histogram of the in-plane principal stress "
                 "difference sigma_1 - sigma_2 (Fig. 15), "
              << description << '\n'
              << "frames = " << frames << '\n'
              << "grain_area = " << total_area << '\n'
              << "mean_Pa = " << mean() << '\n'
              << "maximum_Pa = " << max_difference << '\n'
              << "threshold_Pa = " << threshold << '\n'
              << "fraction_above_threshold = " << fraction_above_threshold()
              << '\n'
              << std::flush;
          failure = write_failure(out, summary);
        }
        const std::string partial = filename + ".partial";
        if (failure.empty())
          {
            std::ofstream out(partial);
            out << std::setprecision(8) << "lower_Pa,upper_Pa,area_fraction\n";
            const double scale = total_area > 0 ? 1. / total_area : 0.;
            for (unsigned int b = 0; b < area.size(); ++b)
              out << b * bin_width << ',' << (b + 1) * bin_width << ','
                  << area[b] * scale << '\n';
            out << area.size() * bin_width << ",inf," << overflow_area * scale
                << '\n';
            out.flush();
            failure = write_failure(out, partial);
          }
        if (failure.empty())
          std::filesystem::rename(partial, filename);
      }
    collective_check(failure, communicator);
  }


  template <int dim>
  StressHistogram
  measure_stress_histogram(const MaterialPoints<dim> &points,
                           const unsigned int         n_bins,
                           const double               maximum,
                           const double               threshold)
  {
    using PP = PointProperties<dim>;
    StressHistogram histogram(n_bins, maximum, threshold);
    for (const auto &particle : points.handler())
      {
        const ArrayView<const double> q = particle.get_properties();
        histogram.add(in_plane_stress_difference(
                        PP::get_tensor(q.data(), PP::stress)),
                      q[PP::volume]);
      }
    histogram.sum_over(points.communicator());
    return histogram;
  }


  template double
  in_plane_stress_difference<2>(const SymmetricTensor<2, 2> &);
  template double
  in_plane_stress_difference<3>(const SymmetricTensor<2, 3> &);
  template PointStress
  point_stress<2>(const ArrayView<const double> &, const MaterialModel<2> &);
  template PointStress
  point_stress<3>(const ArrayView<const double> &, const MaterialModel<3> &);
  template StressHistogram
  measure_stress_histogram<2>(const MaterialPoints<2> &,
                              const unsigned int,
                              const double,
                              const double);
  template StressHistogram
  measure_stress_histogram<3>(const MaterialPoints<3> &,
                              const unsigned int,
                              const double,
                              const double);
} // namespace gmpm
