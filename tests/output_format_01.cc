// Output/Format = hdf5 (issue 15 item 5): the scene of checkpoint_scene.h
// writes its particle frames as particles-NNNNN.h5 listed in
// particles.xdmf.
//
// - The last frame holds every material point of the final state: the
//   positions and grain numbers read from the HDF5 file equal those of the
//   points (gathered from all ranks, sorted) exactly, the masses and
//   velocities to their rounding to float (deal.II keeps patch data, VTU
//   and HDF5 alike, in single precision).
// - The XDMF record lists one entry per frame with its time.
// - Resumed from a checkpoint at half time, the run writes the same XDMF
//   record and the same last frame (the points' datasets are identical).
//@ label debug

#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include <algorithm>
#include <array>
#include <hdf5.h>

#include "checkpoint_scene.h"
#include "tests.h"

namespace
{
  const std::string hdf5_output = R"(
subsection Output
  set Format = hdf5
end
subsection Checkpoint
  set Interval = 1.5e-4
end
)";

  /** Dataset @p name of the HDF5 file @p file, with its number of columns
   *  (rank 0 reads; empty if missing). */
  std::vector<double>
  read_dataset(const std::string &file,
               const std::string &name,
               unsigned int      &n_columns)
  {
    std::vector<double> data;
    n_columns           = 0;
    const hid_t h5      = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t set     = H5Dopen2(h5, name.c_str(), H5P_DEFAULT);
    const hid_t space   = H5Dget_space(set);
    hsize_t     dims[2] = {0, 1};
    const int   rank    = H5Sget_simple_extent_dims(space, dims, nullptr);
    if (rank >= 1)
      {
        n_columns = rank == 2 ? dims[1] : 1;
        data.resize(dims[0] * n_columns);
        H5Dread(
          set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
      }
    H5Sclose(space);
    H5Dclose(set);
    H5Fclose(h5);
    return data;
  }

  /** (x, y, mass, grain, vx, vy) of every point of an HDF5 frame. */
  std::vector<std::array<double, 6>>
  frame_points(const std::string &file)
  {
    unsigned int nodes_columns, mass_columns, grain_columns, velocity_columns;
    const auto   nodes    = read_dataset(file, "nodes", nodes_columns);
    const auto   mass     = read_dataset(file, "mass", mass_columns);
    const auto   grain    = read_dataset(file, "grain", grain_columns);
    const auto   velocity = read_dataset(file, "velocity", velocity_columns);
    std::vector<std::array<double, 6>> points;
    if (nodes_columns != 2 || velocity_columns < 2)
      return points;
    for (unsigned int i = 0; i < mass.size(); ++i)
      points.push_back({nodes[2 * i],
                        nodes[2 * i + 1],
                        mass[i],
                        grain[i],
                        velocity[velocity_columns * i],
                        velocity[velocity_columns * i + 1]});
    std::sort(points.begin(), points.end());
    return points;
  }

  /** Run @p prm_file to its end (from @p checkpoint if given); rank 0 gets
   *  the final points, sorted, as frame_points() gives them. */
  std::vector<std::array<double, 6>>
  run(const std::string &prm_file, const std::string &checkpoint = "")
  {
    gmpm::parameters::RunParameters<2> prm;
    prm.read(prm_file);
    gmpm::Simulator<2> simulator(prm, MPI_COMM_WORLD);
    simulator.run(checkpoint);
    using PP = gmpm::PointProperties<2>;
    std::vector<std::array<double, 6>> local;
    for (const auto &p : simulator.material_points().handler())
      {
        const double *q = p.get_properties().data();
        local.push_back({p.get_location()[0],
                         p.get_location()[1],
                         q[PP::mass],
                         q[PP::grain],
                         q[PP::velocity],
                         q[PP::velocity + 1]});
      }
    std::vector<std::array<double, 6>> all;
    for (const auto &part : Utilities::MPI::gather(MPI_COMM_WORLD, local))
      all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end());
    return all;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  write_file("hdf5.prm", checkpoint_scene("hdf5", false, hdf5_output));
  const auto final_points     = run("hdf5.prm");
  const auto frame            = root ? frame_points("hdf5/particles-00006.h5") :
                                       std::vector<std::array<double, 6>>();
  double     field_difference = 0;
  bool       exact            = root && frame.size() == final_points.size();
  for (unsigned int i = 0; exact && i < frame.size(); ++i)
    {
      exact = exact && frame[i][0] == final_points[i][0] &&
              frame[i][1] == final_points[i][1] &&
              frame[i][3] == final_points[i][3];
      for (const unsigned int k : {2, 4, 5})
        field_difference =
          std::max(field_difference,
                   std::abs(frame[i][k] - final_points[i][k]) /
                     std::max(std::abs(final_points[i][k]), 1e-300));
    }
  const std::string xdmf  = root ? file_text("hdf5/particles.xdmf") : "";
  unsigned int      times = 0;
  for (std::size_t at = xdmf.find("<Time Value"); at != std::string::npos;
       at             = xdmf.find("<Time Value", at + 1))
    ++times;
  if (root)
    deallog << "last frame: " << frame.size() << " points, positions and "
            << "grains equal to the final points': " << check(exact)
            << ", masses and velocities within the rounding to float of "
            << "deal.II's patches (6e-8): " << check(field_difference <= 6e-8)
            << "; particles.xdmf lists " << times << " frames" << std::endl;

  copy_directory("hdf5", "hdf5_resumed");
  write_file("hdf5_resumed.prm",
             checkpoint_scene("hdf5_resumed", false, hdf5_output));
  run("hdf5_resumed.prm", checkpoints("hdf5_resumed").front());
  if (root)
    {
      std::string resumed_xdmf = file_text("hdf5_resumed/particles.xdmf");
      deallog << "resumed at half time: same XDMF record: "
              << check(!xdmf.empty() && resumed_xdmf == xdmf)
              << ", same last frame: "
              << check(!frame.empty() &&
                       frame_points("hdf5_resumed/particles-00006.h5") == frame)
              << std::endl;
    }
}
