#include <gmpm/io/checkpoint_file.h>
#include <gmpm/io/collective_check.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cstdio>
#include <filesystem>
#include <hdf5.h>
#include <type_traits>

namespace gmpm
{
  using namespace dealii;

  static_assert(std::is_same<hid_t, std::int64_t>::value,
                "hid_t is kept as std::int64_t in the header");

  const char *const checkpoint_format = "gmpm checkpoint, format 1";

  namespace
  {
    /** Closes an HDF5 identifier with @p close when it goes out of scope. */
    struct Handle
    {
      Handle(const hid_t id, herr_t (*close)(hid_t))
        : id(id)
        , close(close)
      {}
      ~Handle()
      {
        if (id >= 0)
          close(id);
      }
      operator hid_t() const
      {
        return id;
      }
      hid_t id;
      herr_t (*close)(hid_t);
    };

    /** Collective transfer property list. */
    Handle
    collective_transfer()
    {
      Handle plist(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
      H5Pset_dxpl_mpio(plist, H5FD_MPIO_COLLECTIVE);
      return plist;
    }

    /** Write rows [offset, offset + count) of a dataset of @p type. */
    std::string
    write_rows(const hid_t        file,
               const std::string &name,
               const hid_t        type,
               const hsize_t      n_rows,
               const hsize_t      n_columns,
               const hsize_t      offset,
               const hsize_t      count,
               const void        *data,
               const std::string &filename)
    {
      const hsize_t dims[2] = {n_rows, n_columns};
      const int     rank    = n_columns > 0 ? 2 : 1;
      Handle        space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
      Handle        dataset(H5Dcreate2(file,
                                name.c_str(),
                                type,
                                space,
                                H5P_DEFAULT,
                                H5P_DEFAULT,
                                H5P_DEFAULT),
                     H5Dclose);
      const hsize_t start[2] = {offset, 0};
      const hsize_t size[2]  = {count, n_columns};
      Handle        memory(H5Screate_simple(rank, size, nullptr), H5Sclose);
      if (count > 0)
        H5Sselect_hyperslab(
          space, H5S_SELECT_SET, start, nullptr, size, nullptr);
      else
        {
          H5Sselect_none(space);
          H5Sselect_none(memory);
        }
      const Handle transfer = collective_transfer();
      if (dataset < 0 ||
          H5Dwrite(dataset, type, memory, space, transfer, data) < 0)
        return "Cannot write the dataset '" + name + "' of the checkpoint <" +
               filename + "> (a full disk?).";
      return "";
    }
  } // namespace


  CheckpointWriter::CheckpointWriter(const std::string &filename,
                                     const MPI_Comm     communicator)
    : filename(filename)
    , communicator(communicator)
    , file(-1)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(access, communicator, MPI_INFO_NULL);
    file              = H5Fcreate((filename + ".tmp").c_str(),
                     H5F_ACC_TRUNC,
                     H5P_DEFAULT,
                     access);
    const bool failed = Utilities::MPI::max(file < 0 ? 1 : 0, communicator);
    AssertThrow(!failed,
                ExcMessage("Cannot create the checkpoint <" + filename +
                           ".tmp> (is the output directory writable?)."));
    write_bytes("format", checkpoint_format);
  }


  CheckpointWriter::~CheckpointWriter()
  {
    if (file >= 0)
      {
        close();
        if (Utilities::MPI::this_mpi_process(communicator) == 0)
          std::remove((filename + ".tmp").c_str());
      }
  }


  void
  CheckpointWriter::close()
  {
    H5Fclose(file);
    file = -1;
  }


  void
  CheckpointWriter::write_table(const std::string         &name,
                                const unsigned int         n_columns,
                                const std::vector<double> &local_rows)
  {
    AssertThrow(n_columns > 0 && local_rows.size() % n_columns == 0,
                ExcInternalError());
    const unsigned long long n_local = local_rows.size() / n_columns;
    const std::vector<unsigned long long> counts =
      Utilities::MPI::all_gather(communicator, n_local);
    unsigned long long offset = 0, n_rows = 0;
    for (unsigned int r = 0; r < counts.size(); ++r)
      {
        if (r < Utilities::MPI::this_mpi_process(communicator))
          offset += counts[r];
        n_rows += counts[r];
      }
    collective_check(write_rows(file,
                                name,
                                H5T_NATIVE_DOUBLE,
                                n_rows,
                                n_columns,
                                offset,
                                n_local,
                                local_rows.data(),
                                filename),
                     communicator);
  }


  void
  CheckpointWriter::write_bytes(const std::string &name,
                                const std::string &bytes)
  {
    const bool root = Utilities::MPI::this_mpi_process(communicator) == 0;
    const unsigned long long size =
      Utilities::MPI::broadcast(communicator,
                                static_cast<unsigned long long>(bytes.size()));
    collective_check(write_rows(file,
                                name,
                                H5T_NATIVE_CHAR,
                                size,
                                0,
                                0,
                                root ? size : 0,
                                bytes.data(),
                                filename),
                     communicator);
  }


  void
  CheckpointWriter::commit()
  {
    const herr_t closed = H5Fclose(file);
    file                = -1;
    std::string failure;
    if (Utilities::MPI::max(closed < 0 ? 1 : 0, communicator))
      failure = "Cannot finish the checkpoint <" + filename + ".tmp>.";
    else if (Utilities::MPI::this_mpi_process(communicator) == 0 &&
             std::rename((filename + ".tmp").c_str(), filename.c_str()) != 0)
      failure = "Cannot rename <" + filename + ".tmp> to <" + filename + ">.";
    collective_check(failure, communicator);
  }


  namespace
  {
    /** The dataset @p name of elements T (HDF5 type @p type), checked to be
     *  of @p n_columns columns (0: one-dimensional). */
    template <typename T>
    std::vector<T>
    read_dataset(const hid_t        file,
                 const std::string &name,
                 const hid_t        type,
                 const unsigned int n_columns,
                 const std::string &filename)
    {
      const std::string damaged = "The checkpoint <" + filename +
                                  "> has no readable dataset '" + name +
                                  "' (a truncated or damaged file?).";
      AssertThrow(H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0,
                  ExcMessage(damaged));
      Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
      Handle space(H5Dget_space(dataset), H5Sclose);
      AssertThrow(dataset >= 0 && space >= 0, ExcMessage(damaged));
      const int rank    = H5Sget_simple_extent_ndims(space);
      hsize_t   dims[2] = {0, 0};
      AssertThrow(rank == (n_columns > 0 ? 2 : 1) &&
                    H5Sget_simple_extent_dims(space, dims, nullptr) == rank &&
                    (n_columns == 0 || dims[1] == n_columns),
                  ExcMessage("The dataset '" + name + "' of the checkpoint <" +
                             filename +
                             "> does not have the layout this run needs "
                             "(another scene, material state size or "
                             "dimension?)."));
      std::vector<T> data(dims[0] * std::max(1u, n_columns));
      AssertThrow(
        data.empty() ||
          H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) >=
            0,
        ExcMessage(damaged));
      return data;
    }
  } // namespace


  CheckpointReader::CheckpointReader(const std::string &filename,
                                     const MPI_Comm     communicator)
    : filename(filename)
    , file(-1)
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    AssertThrow(std::filesystem::is_regular_file(filename),
                ExcMessage("The checkpoint <" + filename +
                           "> does not exist or is not a file."));
    AssertThrow(H5Fis_hdf5(filename.c_str()) > 0,
                ExcMessage("<" + filename +
                           "> is not a checkpoint: not an HDF5 file (or "
                           "truncated to less than its header)."));
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(access, communicator, MPI_INFO_NULL);
    file = H5Fopen(filename.c_str(), H5F_ACC_RDONLY, access);
    AssertThrow(file >= 0,
                ExcMessage("Cannot open the checkpoint <" + filename +
                           "> (truncated or damaged?)."));
    AssertThrow(H5Lexists(file, "format", H5P_DEFAULT) > 0,
                ExcMessage("<" + filename +
                           "> is an HDF5 file but not a gmpm checkpoint (no "
                           "dataset 'format')."));
    const std::string format = read_bytes("format");
    AssertThrow(format == checkpoint_format,
                ExcMessage("<" + filename + "> is a checkpoint of format '" +
                           format + "'; this gmpm reads '" + checkpoint_format +
                           "'."));
  }


  CheckpointReader::~CheckpointReader()
  {
    if (file >= 0)
      H5Fclose(file);
  }


  std::vector<double>
  CheckpointReader::read_table(const std::string &name,
                               const unsigned int n_columns) const
  {
    return read_dataset<double>(
      file, name, H5T_NATIVE_DOUBLE, n_columns, filename);
  }


  std::string
  CheckpointReader::read_bytes(const std::string &name) const
  {
    const std::vector<char> data =
      read_dataset<char>(file, name, H5T_NATIVE_CHAR, 0, filename);
    return std::string(data.begin(), data.end());
  }


  const std::string &
  CheckpointReader::name() const
  {
    return filename;
  }
} // namespace gmpm
