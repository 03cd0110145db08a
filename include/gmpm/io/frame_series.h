#ifndef gmpm_io_frame_series_h
#define gmpm_io_frame_series_h

#include <gmpm/parameters/output.h>

#include <deal.II/base/data_out_base.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <map>
#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * A time series of output frames, so ParaView opens a run as one series:
   *
   * - vtu: NAME-NNNNN.vtu (one file per rank plus NAME-NNNNN.pvtu under
   *   MPI) and the record NAME.pvd listing each frame with its time;
   * - hdf5: NAME-NNNNN.h5, one file per frame written by all ranks together
   *   (parallel HDF5), and the XDMF record NAME.xdmf (open it with the
   *   XDMF reader), for runs whose per-rank VTU pieces become unwieldy.
   *
   * The record is rewritten (via a temporary file and rename) after every
   * frame, so it is valid whenever a run stops.
   */
  class FrameSeries
  {
  public:
    FrameSeries(const std::string             &directory,
                const std::string             &name,
                const parameters::OutputFormat format,
                const MPI_Comm                 communicator);

    /**
     * Write @p data as the next frame at simulated time @p time (s). A VTU
     * frame carries the time and the frame number (TIME and CYCLE
     * field data) and the unit of each field named in @p physical_units.
     */
    template <int dim, int spacedim>
    void
    write_frame(DataOutInterface<dim, spacedim>          &data,
                const double                              time,
                const std::map<std::string, std::string> &physical_units);

    /** The frames listed so far (checkpoints: a resumed run continues the
     *  record). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &frames &xdmf_entries;
    }

  private:
    /** The frame as NAME-NNNNN.h5 (@p file) and the XDMF record. */
    template <int dim, int spacedim>
    void
    write_hdf5_frame(const DataOutInterface<dim, spacedim> &data,
                     const std::string                     &file,
                     const double                           time);

    const std::string                           directory;
    const std::string                           name;
    const parameters::OutputFormat              format;
    const MPI_Comm                              communicator;
    std::vector<std::pair<double, std::string>> frames;
    /** The frames' entries of the XDMF record (hdf5). */
    std::vector<XDMFEntry> xdmf_entries;
  };
} // namespace gmpm

#endif
