#ifndef gmpm_io_vtu_series_h
#define gmpm_io_vtu_series_h

#include <deal.II/base/data_out_base.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * A time series of VTU frames NAME-NNNNN.vtu (one file per rank plus
   * NAME-NNNNN.pvtu under MPI) and the record NAME.pvd listing each frame
   * with its time, so ParaView opens a run as one series. The record is
   * rewritten (via a temporary file and rename) after every frame, so it is
   * valid whenever a run stops.
   */
  class VtuSeries
  {
  public:
    VtuSeries(const std::string &directory,
              const std::string &name,
              const MPI_Comm     communicator);

    /** Write @p data as the next frame at simulated time @p time. */
    template <int dim, int spacedim>
    void
    write_frame(const DataOutInterface<dim, spacedim> &data, const double time);

    /** Frames written so far. */
    unsigned int
    n_frames() const;

    /** The frames listed so far (checkpoints: a resumed run continues the
     *  record). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &frames;
    }

  private:
    const std::string                           directory;
    const std::string                           name;
    const MPI_Comm                              communicator;
    std::vector<std::pair<double, std::string>> frames;
  };
} // namespace gmpm

#endif
