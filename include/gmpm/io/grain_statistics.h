#ifndef gmpm_io_grain_statistics_h
#define gmpm_io_grain_statistics_h

#include <gmpm/diagnostics/grain_forces.h>
#include <gmpm/diagnostics/grain_motion.h>
#include <gmpm/io/statistics_file.h>

#include <string>
#include <vector>

namespace gmpm
{
  /**
   * The per-grain table (Output/Write grain statistics): one row per grain
   * and recorded step with its rigid-body measures (GrainMotion), so that
   * trajectories, rolling and rebounds are read without parsing VTU files.
   */
  template <int dim>
  class GrainStatistics
  {
  public:
    /** Open @p filename on rank 0 and write the documented header; see
     *  StatisticsFile for @p continue_after_step. */
    GrainStatistics(const std::string                &filename,
                    const unsigned int                precision,
                    const MPI_Comm                    communicator,
                    const std::optional<unsigned int> continue_after_step = {});

    /** The rows of step @p step at time @p time (s): the grains' motion
     *  and the mean forces on them since the previous rows. */
    void
    write(const unsigned int                     step,
          const double                           time,
          const std::vector<GrainMotion<dim>>   &motion,
          const typename GrainForces<dim>::Mean &forces);

  private:
    Statistics     row;
    StatisticsFile file;
  };
} // namespace gmpm

#endif
