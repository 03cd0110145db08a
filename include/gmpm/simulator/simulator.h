#ifndef gmpm_simulator_simulator_h
#define gmpm_simulator_simulator_h

#include <gmpm/contact/grain_contact.h>
#include <gmpm/contact/walls.h>
#include <gmpm/diagnostics/energy.h>
#include <gmpm/diagnostics/energy_ledger.h>
#include <gmpm/diagnostics/statistics.h>
#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/fields/grid_nodes.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/integrators/step_context.h>
#include <gmpm/integrators/time_integrator.h>
#include <gmpm/integrators/time_step_controller.h>
#include <gmpm/io/frame_series.h>
#include <gmpm/io/grain_statistics.h>
#include <gmpm/io/statistics_file.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/parameters/run_parameters.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/particle_grid_transfer.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gmpm
{
  /** What a finished run reports (used by tests and benchmarks). */
  struct RunSummary
  {
    unsigned int n_steps;
    double       end_time;
    double       initial_energy;
    double       final_energy;
    /** max_n |E^n - E^0| / E^0 over the recorded steps. */
    double max_relative_energy_change;
    /** Wall seconds spent in the time loop. */
    double             loop_seconds;
    unsigned long long n_points;
    /** Implicit solver totals (Table I), zero for the explicit scheme. */
    unsigned long long newton_iterations;
    unsigned long long linear_iterations;
    unsigned long long residual_evaluations;
    unsigned long long preconditioner_builds;
    unsigned long long halvings;
    /** Solves that left the probed Jacobian for the matrix-free product. */
    unsigned long long matrix_free_fallbacks;
  };

  /**
   * One run: owns the grid, material points, per-grain fields and the
   * integrator, and runs the time loop of Section 3.3 (every step starts
   * from particle data: locate, particle -> grid, advance, grid ->
   * particles), writing statistics and VTU frames.
   */
  template <int dim>
  class Simulator
  {
  public:
    /** Set up from checked parameters; writes nothing yet. */
    Simulator(const parameters::RunParameters<dim> &parameters,
              const MPI_Comm                        communicator);

    /** initialize() or resume(@p checkpoint) if one is given, advance()
     *  until it returns false, finish(). */
    RunSummary
    run(const std::string &checkpoint = "");

    /**
     * Create the output directory and files, transfer the initial state
     * to the grid and record step 0.
     */
    void
    initialize();

    /**
     * Continue the run that wrote @p checkpoint (checkpoint-NNNNNNN.h5)
     * instead of initialize(): its points (re-inserted by location, so the
     * number of ranks may differ), footprints, bonds, attached grains,
     * statistics sums and output series; the statistics files keep their
     * rows up to the checkpoint's step and continue. The parameters may
     * differ from the checkpointed run's where the scene's layout allows
     * (e.g. a later End time); the differences are printed. Collective.
     */
    void
    resume(const std::string &checkpoint);

    /** One time step with its statistics and output; false at the end. */
    bool
    advance();

    /** Print and return the summary of the run. */
    RunSummary
    finish();

    /** The material points (read-only), e.g. for tests. */
    const MaterialPoints<dim> &
    material_points() const;

    /** Energies of the current state (collective). */
    EnergyBalance<dim>
    energy_balance() const;

    /** Histogram of sigma_1 - sigma_2 now, Fig. 15 (collective). */
    StressHistogram
    stress_histogram() const;

    /** Simulated time reached. */
    double
    current_time() const;

  private:
    /** The fields of contact and gap checks the transfer fills. */
    typename ParticleGridTransfer<dim>::ContactFields
    contact_fields() const;
    /** The time step from the current state (TimeStepController). */
    double
    time_step() const;
    /** Print the least number of steps the run needs and refuse it above
     *  'Maximum predicted steps', before anything is written. */
    void
    check_predicted_steps() const;

    /**
     * Print the scene's time scales: the explicit step (122), the wave
     * crossing time of the largest grain that is not driven, the loading
     * time (a grain size at the fastest driver speed, or the free-fall
     * time over a grain size under gravity; at most the end time) and, for
     * an explicit run loaded 100 or more times slower than a wave crosses
     * a grain, that the implicit integrator is likely cheaper.
     */
    void
    report_time_scales() const;
    /** Stop an implicit run whose energy exceeds the bound (89)-(90) by
     *  more than 'Energy bound tolerance' (after a statistics row). */
    void
    check_energy_bound(const EnergyBalance<dim> &energy) const;
    /** Set every entry of the statistics row of the current state. */
    void
    fill_statistics(const double              dt,
                    const EnergyBalance<dim> &energy,
                    const StepReport         &report);
    void
    write_frames(const double time);
    /** The statistics row (and grain rows) of the current state. */
    void
    write_statistics(const double              dt,
                     const EnergyBalance<dim> &energy,
                     const StepReport         &report);
    /**
     * Prepare the output directory and open the statistics files and VTU
     * series; a resumed run continues those of @p resumed_step.
     */
    void
    open_output(const std::optional<unsigned int> resumed_step);
    /** Whether a checkpoint is due after this step: its interval, the
     *  wall time (@p wall_time_up), a caught @p signal, or the end of a
     *  checkpointing run. */
    bool
    checkpoint_due(const bool finished,
                   const int  signal,
                   const bool wall_time_up);
    /** Write checkpoint-NNNNNNN.h5 of the current state. Collective. */
    void
    write_checkpoint();
    /** The run's state other than points, footprints and the per-rank
     *  sums (checkpoints). */
    std::string
    pack_state() const;
    /** What unpack_state() reads for others to restore. */
    struct UnpackedState
    {
      std::vector<unsigned int> footprint_rebuilds;
      types::particle_index     n_lost_points;
      /** Start of the grain forces' window (s). */
      double window_start;
    };
    UnpackedState
    unpack_state(const std::string &bytes);

    const parameters::RunParameters<dim> &prm;
    const MPI_Comm                        communicator;
    ConditionalOStream                    pcout;
    /** Wall times of rank 0's sections, printed by finish(); without
     *  communication, so a run that stops with an error is never held up
     *  by the timer and prints the error alone. */
    TimerOutput timer;

    BackgroundGrid<dim>                              grid;
    GridNodes<dim>                                   grid_nodes;
    std::vector<std::unique_ptr<MaterialModel<dim>>> materials;
    MaterialPoints<dim>                              points;
    std::vector<std::unique_ptr<GrainField<dim>>>    grains;
    ParticleGridTransfer<dim>                        transfer;
    PrescribedMotion<dim>                            prescribed_motion;
    std::unique_ptr<GrainContact<dim>>               contact;
    Walls<dim>                                       walls;
    StepContext<dim>                                 step_context;
    TimeStepController<dim>                          time_step_controller;
    std::unique_ptr<TimeIntegrator<dim>>             integrator;

    /** The entries of the statistics row (run_statistics()). */
    Statistics                            statistics;
    std::unique_ptr<StatisticsFile>       statistics_file;
    std::unique_ptr<GrainStatistics<dim>> grain_statistics;
    /** The contact and wall forces of the grain statistics. */
    std::unique_ptr<GrainForces<dim>> grain_forces;
    std::unique_ptr<FrameSeries>      particle_series;
    std::unique_ptr<FrameSeries>      grid_series;

    double       time;
    unsigned int step;
    double       next_output;
    double       initial_energy;
    /** Largest total energy of the recorded rows so far. */
    double max_energy;
    /** E_s of the relative energy columns: E^0, or max_energy if E^0 = 0. */
    double energy_scale;
    /** This rank's terms of Eq. (85) summed over the steps so far. */
    EnergyLedger ledger;
    /** VTU frames written so far; numbers the histogram files. */
    unsigned int n_frames;
    /** Histogram summed over the frames in the accumulation window. */
    std::unique_ptr<StressHistogram> accumulated_histogram;
    /** Simulated time of the next checkpoint (s). */
    double next_checkpoint;
    /** The step and time the run started (or resumed) from. */
    unsigned int                          first_step;
    double                                start_time;
    std::chrono::steady_clock::time_point last_checkpoint;
    RunSummary                            summary;
    std::chrono::steady_clock::time_point start;
    std::chrono::steady_clock::time_point last_progress;
  };
} // namespace gmpm

#endif
