#include <gmpm/io/collective_check.h>
#include <gmpm/io/frame_series.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <cstdio>
#include <fstream>

namespace gmpm
{
  FrameSeries::FrameSeries(const std::string             &directory,
                           const std::string             &name,
                           const parameters::OutputFormat format,
                           const MPI_Comm                 communicator)
    : directory(directory)
    , name(name)
    , format(format)
    , communicator(communicator)
  {}


  template <int dim, int spacedim>
  void
  FrameSeries::write_frame(
    DataOutInterface<dim, spacedim>          &data,
    const double                              time,
    const std::map<std::string, std::string> &physical_units)
  {
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
    const unsigned int rank    = Utilities::MPI::this_mpi_process(communicator);
    const std::string  stem =
      name + "-" + Utilities::int_to_string(frames.size(), 5);
    if (format == parameters::OutputFormat::hdf5)
      {
        write_hdf5_frame(data, stem + ".h5", time);
        return;
      }
    data.set_flags(
      DataOutBase::VtkFlags(time,
                            frames.size(),
                            true,
                            DataOutBase::VtkFlags::best_compression,
                            false,
                            physical_units));

    std::string record, failure;
    if (n_ranks == 1)
      {
        record = stem + ".vtu";
        std::ofstream out(directory + "/" + record);
        data.write_vtu(out);
        failure = write_failure(out, directory + "/" + record);
      }
    else
      {
        const std::string piece =
          stem + "." + Utilities::int_to_string(rank, 4) + ".vtu";
        std::ofstream out(directory + "/" + piece);
        data.write_vtu(out);
        failure = write_failure(out, directory + "/" + piece);
        record  = stem + ".pvtu";
        if (rank == 0 && failure.empty())
          {
            std::vector<std::string> pieces;
            for (unsigned int r = 0; r < n_ranks; ++r)
              pieces.push_back(stem + "." + Utilities::int_to_string(r, 4) +
                               ".vtu");
            std::ofstream pvtu(directory + "/" + record);
            data.write_pvtu_record(pvtu, pieces);
            failure = write_failure(pvtu, directory + "/" + record);
          }
      }
    collective_check(failure, communicator);

    frames.emplace_back(time, record);
    if (rank == 0)
      {
        const std::string pvd = directory + "/" + name + ".pvd";
        {
          std::ofstream out(pvd + ".tmp");
          DataOutBase::write_pvd_record(out, frames);
          out.flush();
          failure = write_failure(out, pvd + ".tmp");
        }
        if (failure.empty())
          std::rename((pvd + ".tmp").c_str(), pvd.c_str());
      }
    collective_check(failure, communicator);
  }


  template <int dim, int spacedim>
  void
  FrameSeries::write_hdf5_frame(const DataOutInterface<dim, spacedim> &data,
                                const std::string                     &file,
                                const double                           time)
  {
    DataOutBase::DataOutFilter filter(
      DataOutBase::DataOutFilterFlags(false, true));
    data.write_filtered_data(filter);
    data.write_hdf5_parallel(filter, directory + "/" + file, communicator);
    xdmf_entries.push_back(
      data.create_xdmf_entry(filter, file, time, communicator));
    frames.emplace_back(time, file);

    const std::string xdmf = directory + "/" + name + ".xdmf";
    data.write_xdmf_file(xdmf_entries, xdmf + ".tmp", communicator);
    std::string failure;
    if (Utilities::MPI::this_mpi_process(communicator) == 0 &&
        std::rename((xdmf + ".tmp").c_str(), xdmf.c_str()) != 0)
      failure = "Cannot write <" + xdmf + ">.";
    collective_check(failure, communicator);
  }


  template void
  FrameSeries::write_frame<0, 2>(DataOutInterface<0, 2> &,
                                 const double,
                                 const std::map<std::string, std::string> &);
  template void
  FrameSeries::write_frame<0, 3>(DataOutInterface<0, 3> &,
                                 const double,
                                 const std::map<std::string, std::string> &);
  template void
  FrameSeries::write_frame<2, 2>(DataOutInterface<2, 2> &,
                                 const double,
                                 const std::map<std::string, std::string> &);
  template void
  FrameSeries::write_frame<3, 3>(DataOutInterface<3, 3> &,
                                 const double,
                                 const std::map<std::string, std::string> &);
} // namespace gmpm
