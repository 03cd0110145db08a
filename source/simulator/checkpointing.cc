#include <gmpm/fields/footprints.h>
#include <gmpm/io/checkpoint_file.h>
#include <gmpm/io/output_directory.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <chrono>
#include <map>
#include <sstream>

// Checkpoint and resume (the Simulator's members that read and write its
// state; the file format is io/checkpoint_file.h). A checkpoint holds
//   parameters  the run's parameter text (RunParameters::text);
//   state       rank 0's serialized run state (pack_state());
//   rank_state  every rank's sums: its energy ledger and grain impulses;
//   points      every material point (MaterialPoints::checkpoint_rows());
//   footprints  (grain, CellId) of every footprint cell.

namespace gmpm
{
  namespace
  {
    using OArchive = boost::archive::binary_oarchive;
    using IArchive = boost::archive::binary_iarchive;

    /** Columns of the footprint table: grain and CellId. */
    constexpr unsigned int footprint_columns = 5;

    /** A vtu series' frames, or none if the run writes no such series. */
    void
    save_series(OArchive &archive, const std::unique_ptr<FrameSeries> &series)
    {
      const bool present = series != nullptr;
      archive << present;
      if (present)
        archive << *series;
    }

    void
    load_series(IArchive &archive, const std::unique_ptr<FrameSeries> &series)
    {
      bool present = false;
      archive >> present;
      if (present)
        {
          // A series this run no longer writes is read and dropped.
          FrameSeries dropped("",
                              "",
                              parameters::OutputFormat::vtu,
                              MPI_COMM_SELF);
          archive >> (series ? *series : dropped);
        }
    }
  } // namespace


  template <int dim>
  std::string
  Simulator<dim>::pack_state() const
  {
    std::ostringstream out;
    {
      OArchive           archive(out);
      const unsigned int n_grains = grains.size();
      archive << n_grains << time << step << next_output << next_checkpoint
              << initial_energy << max_energy << energy_scale << n_frames
              << time_step_controller;
      archive << summary.max_relative_energy_change << summary.newton_iterations
              << summary.linear_iterations << summary.residual_evaluations
              << summary.preconditioner_builds << summary.halvings
              << summary.matrix_free_fallbacks;
      const bool accumulating = accumulated_histogram != nullptr;
      archive << accumulating;
      if (accumulating)
        archive << *accumulated_histogram;
      const bool with_contact = contact != nullptr;
      archive << with_contact;
      if (with_contact)
        archive << *contact;
      const double prescribed_time = prescribed_motion.current_time(),
                   wall_time       = walls.current_time();
      archive << prescribed_motion.attached_sides() << prescribed_time
              << wall_time;
      std::vector<unsigned int> rebuilds;
      for (const auto &grain : grains)
        rebuilds.push_back(grain->n_rebuilds());
      archive << rebuilds;
      const types::particle_index n_lost = points.n_lost_points();
      const double window = grain_forces ? grain_forces->start() : time;
      archive << n_lost << window;
      save_series(archive, particle_series);
      save_series(archive, grid_series);
    }
    return out.str();
  }


  template <int dim>
  typename Simulator<dim>::UnpackedState
  Simulator<dim>::unpack_state(const std::string &bytes)
  {
    std::istringstream in(bytes);
    IArchive           archive(in);
    unsigned int       n_grains = 0;
    archive >> n_grains;
    AssertThrow(n_grains == grains.size(),
                ExcMessage("The checkpoint holds " + std::to_string(n_grains) +
                           " grains, the parameters have " +
                           std::to_string(grains.size()) +
                           " ('Grains/Number of grains' or the grain set)."));
    archive >> time >> step >> next_output >> next_checkpoint >>
      initial_energy >> max_energy >> energy_scale >> n_frames >>
      time_step_controller;
    summary.initial_energy = initial_energy;
    archive >> summary.max_relative_energy_change >>
      summary.newton_iterations >> summary.linear_iterations >>
      summary.residual_evaluations >> summary.preconditioner_builds >>
      summary.halvings >> summary.matrix_free_fallbacks;
    bool accumulating = false;
    archive >> accumulating;
    accumulated_histogram.reset();
    if (accumulating)
      {
        const parameters::StressDiagnostics &sd = prm.stress_diagnostics;
        accumulated_histogram =
          std::make_unique<StressHistogram>(sd.histogram_bins,
                                            sd.histogram_maximum,
                                            sd.threshold);
        archive >> *accumulated_histogram;
      }
    bool with_contact = false;
    archive >> with_contact;
    AssertThrow(with_contact == (contact != nullptr), ExcInternalError());
    if (with_contact)
      archive >> *contact;
    std::vector<unsigned int> sides;
    double                    prescribed_time = 0, wall_time = 0;
    archive >> sides >> prescribed_time >> wall_time;
    prescribed_motion.attach(sides, prm.boundary);
    prescribed_motion.set_time(prescribed_time);
    walls.set_time(wall_time);
    UnpackedState unpacked;
    archive >> unpacked.footprint_rebuilds >> unpacked.n_lost_points >>
      unpacked.window_start;
    load_series(archive, particle_series);
    load_series(archive, grid_series);
    return unpacked;
  }


  template <int dim>
  void
  Simulator<dim>::write_checkpoint()
  {
    const auto        begin = std::chrono::steady_clock::now();
    const std::string name  = checkpoint_name(prm.output.directory, step);
    // The next step starts from the particle state alone, as a resumed one.
    integrator->discard_reused_state();

    CheckpointWriter file(name, communicator);
    file.write_bytes("parameters", prm.text);
    file.write_bytes("state", pack_state());

    std::ostringstream rank_state;
    {
      OArchive   archive(rank_state);
      const bool with_forces = grain_forces != nullptr;
      archive << ledger << with_forces;
      if (with_forces)
        archive << *grain_forces;
    }
    const std::vector<std::string> all_ranks =
      Utilities::MPI::gather(communicator, rank_state.str());
    std::ostringstream gathered;
    {
      OArchive archive(gathered);
      archive << all_ranks;
    }
    file.write_bytes("rank_state", gathered.str());

    file.write_table("points",
                     points.n_checkpoint_columns(),
                     points.checkpoint_rows());

    std::vector<CellId::binary_type> cell_ids(
      grid.triangulation().n_active_cells());
    for (const auto &[id, index] : grid.owned_cells_by_id())
      cell_ids[index] = id;
    std::vector<double> footprints;
    for (unsigned int g = 0; g < grains.size(); ++g)
      for (const unsigned int c : grains[g]->owned_cells())
        {
          footprints.push_back(g);
          for (const unsigned int k : cell_ids[c])
            footprints.push_back(k);
        }
    file.write_table("footprints", footprint_columns, footprints);
    file.commit();
    remove_old_checkpoints(prm.output.directory,
                           prm.checkpoint.keep,
                           communicator);
    last_checkpoint = std::chrono::steady_clock::now();
    if (prm.output.progress_interval > 0)
      pcout << "step " << step << "  t = " << std::setprecision(4) << time
            << " s: checkpoint " << name << " ("
            << std::chrono::duration<double>(last_checkpoint - begin).count()
            << " s)" << std::endl;
  }


  template <int dim>
  void
  Simulator<dim>::resume(const std::string &checkpoint)
  {
    const CheckpointReader file(checkpoint, communicator);
    const unsigned int rank    = Utilities::MPI::this_mpi_process(communicator);
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);

    const std::vector<std::string> changed =
      parameters::parameter_differences(file.read_bytes("parameters"),
                                        prm.text);
    if (!changed.empty())
      {
        pcout << "Resuming with " << changed.size()
              << " parameter(s) changed from the checkpointed run:\n";
        for (const std::string &change : changed)
          pcout << "  " << change << '\n';
        pcout << std::flush;
      }

    const UnpackedState state = unpack_state(file.read_bytes("state"));
    first_step                = step;
    start_time                = time;
    std::ostringstream at_end;
    at_end << "The checkpoint <" << checkpoint << "> is at t = " << time
           << " s, the end of the run ('Time integration/End time' = "
           << prm.time.end_time
           << " s): raise the End time to continue the run.";
    AssertThrow(time < prm.time.end_time * (1 - 1e-12),
                ExcMessage(at_end.str()));

    // The sums of each rank; on another number of ranks rank 0 takes them
    // all (only their totals over the ranks are ever used).
    std::vector<std::string> all_ranks;
    {
      std::istringstream in(file.read_bytes("rank_state"));
      IArchive           archive(in);
      archive >> all_ranks;
    }
    ledger = EnergyLedger();
    if (prm.output.write_grain_statistics)
      grain_forces =
        std::make_unique<GrainForces<dim>>(grains.size(), state.window_start);
    for (unsigned int r = 0; r < all_ranks.size(); ++r)
      if (all_ranks.size() == n_ranks ? r == rank : rank == 0)
        {
          std::istringstream in(all_ranks[r]);
          IArchive           archive(in);
          EnergyLedger       part;
          bool               with_forces = false;
          archive >> part >> with_forces;
          ledger.add(part);
          if (with_forces)
            {
              GrainForces<dim> forces(grains.size(), state.window_start);
              archive >> forces;
              if (grain_forces)
                grain_forces->add(forces);
            }
        }

    points.restore(file.read_table("points", points.n_checkpoint_columns()),
                   state.n_lost_points);

    const std::map<CellId::binary_type, unsigned int> owned =
      grid.owned_cells_by_id();
    const std::vector<double> rows =
      file.read_table("footprints", footprint_columns);
    std::vector<std::vector<unsigned int>> footprints(grains.size());
    for (unsigned int r = 0; r < rows.size(); r += footprint_columns)
      {
        CellId::binary_type id;
        for (unsigned int k = 0; k < id.size(); ++k)
          id[k] = static_cast<unsigned int>(rows[r + 1 + k]);
        const auto cell = owned.find(id);
        if (cell != owned.end())
          footprints[static_cast<unsigned int>(rows[r])].push_back(
            cell->second);
      }
    restore_footprints(grid, grid_nodes, grains, footprints);
    for (unsigned int g = 0; g < grains.size(); ++g)
      grains[g]->set_rebuild_count(state.footprint_rebuilds[g]);
    {
      TimerOutput::Scope t(timer, "locate and particles to grid");
      transfer.locate(grains);
      transfer.particles_to_grid(grains, contact_fields());
    }

    open_output(step);
    pcout << "Resumed from " << checkpoint << " at step " << step
          << ", t = " << time << " s" << std::endl;
    start                = std::chrono::steady_clock::now();
    last_progress        = start;
    last_checkpoint      = start;
    summary.final_energy = energy_balance().total();
    summary.n_points     = points.n_global_points();
  }


  template class Simulator<2>;
  template class Simulator<3>;
} // namespace gmpm
