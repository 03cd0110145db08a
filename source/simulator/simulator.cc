#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/integrators/explicit_leapfrog.h>
#include <gmpm/integrators/implicit_theta.h>
#include <gmpm/io/collective_check.h>
#include <gmpm/io/grid_frame.h>
#include <gmpm/io/output_directory.h>
#include <gmpm/io/particle_frame.h>
#include <gmpm/parameters/pattern_tools.h>
#include <gmpm/simulator/interruption.h>
#include <gmpm/simulator/run_statistics.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>

namespace gmpm
{
  template <int dim>
  Simulator<dim>::Simulator(const parameters::RunParameters<dim> &parameters,
                            const MPI_Comm                        communicator)
    : prm(parameters)
    , communicator(communicator)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    , grid(parameters.geometry,
           communicator,
           parameters.boundary.periodic_directions())
    , grid_nodes(grid)
    , materials(create_material_models<dim>(parameters.materials))
    , points(grid, n_state_variables(materials, parameters.grain_material))
    , transfer(grid,
               grid_nodes,
               points,
               materials,
               parameters.grain_material,
               parameters.boundary.wall_sides(),
               parameters.grains.points_per_cell)
    , prescribed_motion(parameters.grains)
    , contact(parameters.grains.grains.size() > 1 ?
                std::make_unique<GrainContact<dim>>(
                  grid_nodes,
                  parameters.contact,
                  parameters.grain_material,
                  prescribed_motion,
                  grid.min_cell_size() /
                    max_wave_speed(materials, parameters.grain_material)) :
                nullptr)
    , walls(parameters.boundary)
    , step_context{transfer,
                   contact.get(),
                   walls,
                   prescribed_motion,
                   BodyForce<dim>(parameters.time),
                   grid,
                   timer}
    , time_step_controller(parameters.time,
                           parameters.implicit_solver,
                           grid.min_cell_size(),
                           max_wave_speed(materials, parameters.grain_material))
    , statistics(run_statistics(dim, prm.output.write_stress_diagnostics))
  {
    const std::string &dir = prm.output.directory;
    const bool         vtu = prm.output.output_interval > 0;
    if (vtu && prm.output.write_particles)
      particle_series = std::make_unique<FrameSeries>(dir,
                                                      "particles",
                                                      prm.output.format,
                                                      communicator);
    if (vtu && prm.output.write_grid)
      grid_series = std::make_unique<FrameSeries>(dir,
                                                  "grid",
                                                  prm.output.format,
                                                  communicator);
    if (prm.time.integrator == parameters::Integrator::implicit_theta)
      integrator = std::make_unique<ImplicitTheta<dim>>(step_context,
                                                        prm.implicit_solver,
                                                        time_step_controller,
                                                        communicator);
    else
      integrator = std::make_unique<ExplicitLeapfrog<dim>>(
        step_context, prm.time.explicit_stress_velocity);
    for (unsigned int g = 0; g < prm.grains.grains.size(); ++g)
      grains.push_back(std::make_unique<GrainField<dim>>(
        grid,
        grid_nodes,
        prm.boundary,
        prm.contact.bonding(),
        contact_fields() != ParticleGridTransfer<dim>::ContactFields::none));

    points.seed(prm.grains, prm.materials, prm.grain_material);

    std::vector<unsigned long long> per_grain(grains.size(), 0);
    for (const auto &particle : points.handler())
      ++per_grain[static_cast<unsigned int>(
        particle.get_properties()[PointProperties<dim>::grain])];
    Utilities::MPI::sum(per_grain, communicator, per_grain);
    for (unsigned int g = 0; g < grains.size(); ++g)
      parameters::require(per_grain[g] > 0,
                          "Grains/Grain " + std::to_string(g + 1),
                          prm.grains.grains[g].describe(),
                          "no seed point of the k x k sub-grid falls inside "
                          "the grain; make it larger or raise 'Points per "
                          "cell'.");
  }


  template <int dim>
  double
  Simulator<dim>::time_step() const
  {
    return time_step_controller.time_step(time,
                                          transfer.max_point_speed() +
                                            walls.max_speed(),
                                          transfer.max_strain_rate(grains));
  }


  template <int dim>
  void
  Simulator<dim>::check_predicted_steps() const
  {
    const double       dt0   = time_step();
    const double       steps = std::ceil(prm.time.end_time / dt0);
    std::ostringstream prediction;
    prediction << "about "
               << (std::isfinite(steps) ? steps :
                                          std::numeric_limits<double>::max())
               << " steps (dt = " << dt0
               << " s at t = 0, to t = " << prm.time.end_time << " s)";
    pcout << "Predicted: " << prediction.str() << std::endl;
    const double limit = prm.time.max_predicted_steps;
    const bool   stopped_earlier =
      prm.time.max_steps > 0 && prm.time.max_steps <= limit;
    std::ostringstream refusal;
    refusal << "The run would need " << prediction.str()
            << ", more than 'Time integration/Maximum predicted steps' = "
            << limit
            << ". Check 'Time integration/End time', 'CFL number' and 'Time "
               "step', and the elastic moduli and densities (the wave "
               "speed), or raise the limit.";
    AssertThrow(limit == 0 || stopped_earlier || steps <= limit,
                ExcMessage(refusal.str()));
  }


  template <int dim>
  void
  Simulator<dim>::report_time_scales() const
  {
    // The grains that deform: driven grains (pistons) are rigid.
    double grain_size = 0;
    for (unsigned int g = 0; g < prm.grains.grains.size(); ++g)
      if (!prescribed_motion.is_driven(g))
        {
          const auto box = prm.grains.grains[g].bounding_box();
          for (unsigned int d = 0; d < dim; ++d)
            grain_size = std::max(grain_size, box.second[d] - box.first[d]);
        }
    const double wave_crossing =
      grain_size / max_wave_speed(materials, prm.grain_material);

    // The fastest wall or driven grain over the run, sampled at 101 times;
    // sampling stops at a non-finite velocity, which the run reports when
    // it gets there.
    double driver_speed = 0;
    try
      {
        for (unsigned int k = 0; k <= 100; ++k)
          {
            step_context.set_time(prm.time.end_time * k / 100.);
            driver_speed = std::max(driver_speed, walls.max_speed());
            for (unsigned int g = 0; g < grains.size(); ++g)
              if (prescribed_motion.is_driven(g))
                driver_speed =
                  std::max(driver_speed, prescribed_motion.velocity(g).norm());
          }
      }
    catch (const ExceptionBase &)
      {}
    step_context.set_time(0);

    std::ostringstream loading;
    double             loading_time = 0;
    if (driver_speed > 0)
      {
        loading_time = grain_size / driver_speed;
        loading << loading_time << " s (a grain size at the fastest wall or "
                << "driven grain, " << driver_speed << " m/s)";
      }
    else if (prm.time.gravity.norm() > 0)
      {
        loading_time = std::sqrt(2 * grain_size / prm.time.gravity.norm());
        loading << loading_time << " s (free fall over a grain size)";
      }
    else
      loading << "none (no walls move, no grain is driven, no gravity)";
    if (loading_time > prm.time.end_time)
      {
        loading_time = prm.time.end_time;
        loading << ", the run ends earlier, at " << loading_time << " s";
      }
    pcout << "Time scales: explicit dt (Eq. (122)) "
          << time_step_controller.cfl_step()
          << " s; wave crossing of the largest grain (" << grain_size << " m) "
          << wave_crossing << " s; loading " << loading.str() << std::endl;
    if (prm.time.integrator == parameters::Integrator::explicit_leapfrog &&
        loading_time >= 100 * wave_crossing)
      pcout << "The loading is " << loading_time / wave_crossing
            << " times slower than a wave crossing: the implicit integrator "
               "('Time integration/Integrator = implicit' with a 'Maximum "
               "time step factor' of 10 or more) is likely cheaper."
            << std::endl;
    if (contact && prm.contact.volume_weighting &&
        prm.contact.volume_weighting_time == 0 &&
        prm.time.integrator == parameters::Integrator::implicit_theta)
      pcout << "Volume weighting removes the fraction V_f of the approach in "
               "every step: the implicit contact force then falls as the "
               "step grows ('Contact/Volume weighting time = 0.25' makes it "
               "independent of the step)."
            << std::endl;
  }


  template <int dim>
  void
  Simulator<dim>::fill_statistics(const double              dt,
                                  const EnergyBalance<dim> &energy,
                                  const StepReport         &report)
  {
    Statistics  &s = statistics;
    const double E = energy.total();
    s.clear();
    s.set("step", step);
    s.set("time", time);
    s.set("dt", dt);
    s.set("particle_kinetic_energy", energy.particle_kinetic);
    s.set("grid_kinetic_energy", energy.grid_kinetic);
    s.set("strain_energy", energy.strain);
    s.set("total_energy", E);
    s.set("relative_energy_change",
          energy_scale > 0 ? (E - initial_energy) / energy_scale : 0.);
    const char *axis[] = {"x", "y", "z"};
    for (unsigned int d = 0; d < dim; ++d)
      s.set(std::string("momentum_") + axis[d], energy.momentum[d]);
    s.set("n_points", energy.n_points);
    s.set("wall_nodes",
          Utilities::MPI::sum(report.walls.n_contact_nodes, communicator));
    s.set("contact_nodes",
          Utilities::MPI::sum(report.grain_contact.n_contact_nodes,
                              communicator));
    const EnergyLedger::Totals ledger_totals = ledger.totals(communicator);
    s.set("normal_contact_work", ledger_totals.normal_work);
    s.set("friction_dissipation", ledger_totals.friction_dissipation);
    s.set("bond_work", ledger_totals.bond_work);
    s.set("bonded_pairs", contact ? contact->n_bonded_pairs() : 0.);
    s.set("debonded_pairs", contact ? contact->n_debonded_pairs() : 0.);
    double dofs = 0, rebuilds = 0;
    for (const auto &grain : grains)
      {
        dofs += grain->n_dofs();
        rebuilds += grain->n_rebuilds();
      }
    s.set("grain_dofs", dofs);
    s.set("footprint_rebuilds", rebuilds);
    s.set("theta_dissipation", ledger_totals.theta_dissipation);
    s.set("lumped_mass_dissipation", ledger_totals.lumped_mass_dissipation);
    const double dissipated = ledger_totals.dissipated();
    s.set("dissipated_energy", dissipated);
    s.set("energy_balance",
          energy_scale > 0 ?
            (E + dissipated - ledger_totals.work() - initial_energy) /
              energy_scale :
            0.);
    s.set("newton_iterations", report.solver.newton_iterations);
    s.set("linear_iterations", report.solver.linear_iterations);
    s.set("residual_evaluations", report.solver.residual_evaluations);
    s.set("preconditioner_builds", report.solver.preconditioner_builds);
    s.set("preconditioner_compositions",
          report.solver.preconditioner_compositions);
    s.set("nonlinear_residual", report.solver.relative_residual);
    s.set("dt_halvings", report.failed_attempts.size());
    s.set("plastic_dissipation", ledger_totals.plastic_dissipation);
    if (prm.output.write_stress_diagnostics)
      {
        const StressHistogram stress = stress_histogram();
        s.set("mean_stress_difference", stress.mean());
        s.set("max_stress_difference", stress.maximum());
        s.set("fraction_above_threshold", stress.fraction_above_threshold());
      }
    s.set("damping_dissipation", ledger_totals.damping_dissipation);
    s.set("gravity_work", ledger_totals.gravity_work);
    s.set("leapfrog_dissipation", ledger_totals.leapfrog_dissipation);
    s.set("driven_grain_work", ledger_totals.driven_grain_work);
  }


  template <int dim>
  void
  Simulator<dim>::write_frames(const double time)
  {
    if (particle_series)
      {
        ParticleFrame<dim> frame(points,
                                 materials,
                                 prm.grain_material,
                                 prm.stress_diagnostics.fringe_order);
        particle_series->write_frame(frame,
                                     time,
                                     ParticleFrame<dim>::physical_units());
      }
    if (prm.output.write_stress_diagnostics)
      {
        const parameters::StressDiagnostics &sd        = prm.stress_diagnostics;
        const StressHistogram                histogram = stress_histogram();
        std::ostringstream                   name, description;
        name << prm.output.directory << "/stress_histogram." << std::setw(4)
             << std::setfill('0') << n_frames << ".csv";
        description << "t = " << time << " s";
        histogram.write(name.str(), description.str(), communicator);
        if (time >= sd.accumulation_start && time <= sd.accumulation_end)
          {
            if (accumulated_histogram)
              accumulated_histogram->add(histogram);
            else
              accumulated_histogram =
                std::make_unique<StressHistogram>(histogram);
            std::ostringstream window;
            window << "accumulated over the output frames with "
                   << sd.accumulation_start << " s <= t <= " << time << " s";
            accumulated_histogram->write(prm.output.directory +
                                           "/stress_histogram_accumulated.csv",
                                         window.str(),
                                         communicator);
          }
      }
    ++n_frames;
    if (grid_series)
      {
        grid_nodes.sum_grains(grains);
        write_grid_frame(grid_nodes, *grid_series, time);
      }
  }


  template <int dim>
  void
  Simulator<dim>::write_statistics(const double              dt,
                                   const EnergyBalance<dim> &energy,
                                   const StepReport         &report)
  {
    max_energy   = std::max(max_energy, energy.total());
    energy_scale = initial_energy > 0 ? initial_energy : max_energy;
    fill_statistics(dt, energy, report);
    statistics_file->write_row(statistics);
    // The row stays on disk for a look at what diverged; the run stops.
    const char *const        axes[]    = {"x", "y", "z"};
    std::vector<std::string> conserved = {"particle_kinetic_energy",
                                          "grid_kinetic_energy",
                                          "strain_energy",
                                          "total_energy"};
    for (unsigned int d = 0; d < dim; ++d)
      conserved.push_back(std::string("momentum_") + axes[d]);
    for (const std::string &name : conserved)
      if (!std::isfinite(statistics[name]))
        {
          std::ostringstream message;
          message << "Step " << step << ", t = " << time << " s: " << name
                  << " is " << statistics[name]
                  << ". The run is unstable or an input is out of range (a "
                     "density, elastic modulus, velocity or function "
                     "value); the statistics so far are kept.";
          AssertThrow(false, ExcMessage(message.str()));
        }
    if (prm.time.integrator == parameters::Integrator::implicit_theta)
      check_energy_bound(energy);
    if (grain_statistics)
      grain_statistics->write(step,
                              time,
                              measure_grain_motion(points, grains.size()),
                              grain_forces->take_mean(time, communicator));
  }


  template <int dim>
  void
  Simulator<dim>::check_energy_bound(const EnergyBalance<dim> &energy) const
  {
    const double tolerance = prm.implicit_solver.energy_bound_tolerance;
    if (tolerance == 0 || energy_scale == 0)
      return;
    const double work = ledger.totals(communicator).work();
    const double excess =
      (energy.total() - work - initial_energy) / energy_scale;
    if (excess <= tolerance)
      return;
    std::ostringstream message;
    message << "Step " << step << ", t = " << time
            << " s: the total energy exceeds the bound E^n <= E^0 + W^n of "
               "the theta scheme (Eqs. (89)-(90), W^n the work of walls, "
               "drivers, bonds and gravity) by "
            << excess
            << " E_s, more than 'Implicit solver/Energy bound tolerance' = "
            << tolerance << ". The point volumes range over V/V0 = "
            << energy.min_volume_ratio << " ... " << energy.max_volume_ratio
            << ": the bound holds for small strains, and the linear material "
               "does no conservative work on volume changes of order one "
               "(an impact near the wave speed); else check that Newton "
               "converges ('Implicit solver/Tolerance').";
    AssertThrow(false, ExcMessage(message.str()));
  }


  template <int dim>
  RunSummary
  Simulator<dim>::run(const std::string &checkpoint)
  {
    if (checkpoint.empty())
      initialize();
    else
      resume(checkpoint);
    while (advance())
      ;
    return finish();
  }


  template <int dim>
  void
  Simulator<dim>::initialize()
  {
    {
      TimerOutput::Scope t(timer, "locate and particles to grid");
      transfer.locate(grains);
      transfer.particles_to_grid(grains, contact_fields());
      if (const unsigned int n_attached =
            prescribed_motion.attach_to_walls(grains, prm.boundary))
        {
          pcout << n_attached << " grain(s) attached to walls" << std::endl;
          // Attached grains start with their wall's velocity.
          using PP = PointProperties<dim>;
          for (auto &particle : points.handler())
            {
              double            *q = particle.get_properties().data();
              const unsigned int g = q[PP::grain];
              if (prescribed_motion.is_driven(g))
                PP::set_velocity(q, prescribed_motion.velocity(g));
            }
          transfer.particles_to_grid(grains, contact_fields());
        }
    }
    time = 0;
    check_predicted_steps();
    report_time_scales();
    n_frames = 0;
    open_output(std::nullopt);

    start                            = std::chrono::steady_clock::now();
    last_progress                    = start;
    last_checkpoint                  = start;
    const EnergyBalance<dim> initial = energy_balance();
    initial_energy                   = initial.total();
    max_energy                       = 0;
    energy_scale                     = 0;
    ledger                           = EnergyLedger();
    accumulated_histogram.reset();
    if (grain_statistics)
      grain_forces = std::make_unique<GrainForces<dim>>(grains.size(), 0.);
    start_time      = 0;
    step            = 0;
    first_step      = 0;
    next_checkpoint = prm.checkpoint.interval;
    write_statistics(0., initial, StepReport());
    if (prm.output.output_interval > 0)
      {
        TimerOutput::Scope t(timer, "output");
        write_frames(0.);
      }
    summary     = RunSummary{0,
                         0.,
                         initial_energy,
                         initial_energy,
                         0.,
                         0.,
                         initial.n_points,
                         0,
                         0,
                         0,
                         0,
                         0,
                         0};
    next_output = prm.output.output_interval;
  }


  template <int dim>
  void
  Simulator<dim>::open_output(const std::optional<unsigned int> resumed_step)
  {
    const std::string &dir = prm.output.directory;
    prepare_output_directory(dir, n_frames, resumed_step, communicator);
    statistics_file = std::make_unique<StatisticsFile>(
      dir + "/" + prm.output.statistics_file,
      statistics,
      prm.output.statistics_precision,
      communicator,
      "gmpm statistics: one row per recorded step",
      resumed_step);
    if (prm.output.write_grain_statistics)
      grain_statistics =
        std::make_unique<GrainStatistics<dim>>(dir + "/grain_statistics.csv",
                                               prm.output.statistics_precision,
                                               communicator,
                                               resumed_step);

    pcout << "gmpm: " << dim << "D, "
          << grid.triangulation().n_global_active_cells() << " cells, "
          << grains.size() << " grain(s), " << points.n_global_points()
          << " material points, "
          << Utilities::MPI::n_mpi_processes(communicator)
          << " MPI rank(s); writing to " << dir << std::endl;
  }


  template <int dim>
  bool
  Simulator<dim>::advance()
  {
    const double end_time = prm.time.end_time;
    const double time_eps = 1e-12 * end_time;

    double dt;
    {
      TimerOutput::Scope t(timer, "strain rates and time step");
      dt = time_step();
    }
    StepReport report;
    {
      TimerOutput::Scope t(timer, "time step");
      report = integrator->step(time, dt, grains);
    }
    if (prm.output.progress_interval > 0)
      for (const auto &failed : report.failed_attempts)
        pcout << "step " << step + 1 << "  t = " << std::setprecision(4) << time
              << " s: dt halved to " << failed.dt / 2 << " s: " << failed.reason
              << std::endl;
    dt = report.dt;
    time_step_controller.step_taken(report);
    ledger.add(report);
    if (grain_forces)
      grain_forces->add(report);
    summary.newton_iterations += report.solver.newton_iterations;
    summary.linear_iterations += report.solver.linear_iterations;
    summary.residual_evaluations += report.solver.residual_evaluations;
    summary.preconditioner_builds += report.solver.preconditioner_builds;
    summary.halvings += report.failed_attempts.size();
    summary.matrix_free_fallbacks += report.solver.matrix_free_fallbacks;
    time += dt;
    ++step;
    const bool finished =
      time >= end_time - time_eps ||
      (prm.time.max_steps > 0 && step >= prm.time.max_steps);
    {
      TimerOutput::Scope t(timer, "locate and particles to grid");
      transfer.locate(grains);
      transfer.particles_to_grid(grains, contact_fields());
    }

    if (finished || step % prm.output.statistics_interval == 0)
      {
        TimerOutput::Scope       t(timer, "diagnostics");
        const EnergyBalance<dim> e = energy_balance();
        write_statistics(dt, e, report);
        summary.final_energy = e.total();
        summary.n_points     = e.n_points;
        if (energy_scale > 0)
          summary.max_relative_energy_change =
            std::max(summary.max_relative_energy_change,
                     std::abs(e.total() - initial_energy) / energy_scale);
      }
    const bool frame_due = prm.output.output_interval > 0 &&
                           (finished || time >= next_output - time_eps);
    if (frame_due)
      {
        TimerOutput::Scope t(timer, "output");
        write_frames(time);
        // The first multiple of the interval after t (a loop adding the
        // interval would not end for an interval far below dt).
        next_output =
          prm.output.output_interval *
          (std::floor((time + time_eps) / prm.output.output_interval) + 1);
      }

    const auto now = std::chrono::steady_clock::now();
    if (prm.output.progress_interval > 0 &&
        std::chrono::duration<double>(now - last_progress).count() >=
          prm.output.progress_interval)
      {
        last_progress  = now;
        const double t = std::chrono::duration<double>(now - start).count();
        pcout << "step " << step << "  t = " << std::setprecision(4) << time
              << " s  dt = " << dt << " s  E = " << summary.final_energy
              << "  elapsed " << std::setprecision(3) << t << " s  left ~"
              << t * (end_time - time) / (time - start_time) << " s"
              << std::endl;
      }

    // One reduction: a signal or a late wall clock on any rank.
    const double since_checkpoint =
      std::chrono::duration<double>(now - last_checkpoint).count();
    std::vector<unsigned int> flags = {
      static_cast<unsigned int>(caught_signal()),
      prm.checkpoint.wall_time_interval > 0 &&
        since_checkpoint >= prm.checkpoint.wall_time_interval};
    Utilities::MPI::max(flags, communicator, flags);
    const int signal = flags[0];
    if (checkpoint_due(finished, signal, flags[1] != 0))
      {
        TimerOutput::Scope t(timer, "checkpoint");
        write_checkpoint();
      }
    if (signal != 0)
      {
        // The output series ends with the state the run stopped in.
        if (prm.output.output_interval > 0 && !frame_due)
          {
            TimerOutput::Scope t(timer, "output");
            write_frames(time);
          }
        std::ostringstream message;
        message << "Stopped by " << signal_name(signal) << " after step "
                << step << " (t = " << time << " s); the checkpoint <"
                << checkpoint_name(prm.output.directory, step)
                << "> holds the state: continue with 'gmpm FILE.prm --resume "
                << checkpoint_name(prm.output.directory, step) << "'.";
        throw RunInterrupted(signal, message.str());
      }
    return !finished;
  }


  template <int dim>
  bool
  Simulator<dim>::checkpoint_due(const bool finished,
                                 const int  signal,
                                 const bool wall_time_up)
  {
    const parameters::Checkpoint &c        = prm.checkpoint;
    const double                  time_eps = 1e-12 * prm.time.end_time;
    bool                          due      = signal != 0 || wall_time_up;
    if (c.interval > 0 && time >= next_checkpoint - time_eps)
      {
        due = true;
        next_checkpoint =
          c.interval * (std::floor((time + time_eps) / c.interval) + 1);
      }
    // A finished run can be continued to a later end time.
    if (finished && (c.interval > 0 || c.wall_time_interval > 0))
      due = true;
    return due;
  }


  template <int dim>
  RunSummary
  Simulator<dim>::finish()
  {
    summary.n_steps  = step;
    summary.end_time = time;
    summary.loop_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    const double steps_run = step - first_step;
    pcout << "Finished: " << step << " steps to t = " << std::setprecision(6)
          << time
          << " s; max |E - E0|/E_s = " << summary.max_relative_energy_change
          << "; " << double(summary.n_points) * steps_run / summary.loop_seconds
          << " particle-steps/s; points lost through open sides: "
          << points.n_lost_points() << std::endl;
    if (prm.time.integrator == parameters::Integrator::implicit_theta)
      pcout << "Implicit solver totals (Table I): Newton iterations "
            << summary.newton_iterations << ", linear iterations "
            << summary.linear_iterations << ", linear its./Newton it. "
            << (summary.newton_iterations > 0 ?
                  double(summary.linear_iterations) /
                    summary.newton_iterations :
                  0.)
            << ", residual evaluations " << summary.residual_evaluations
            << ", preconditioner builds " << summary.preconditioner_builds
            << ", dt halvings " << summary.halvings
            << (prm.implicit_solver.krylov_operator ==
                    parameters::KrylovOperator::probed_jacobian ?
                  ", matrix-free fallbacks " +
                    std::to_string(summary.matrix_free_fallbacks) :
                  std::string())
            << std::endl;
    timer.print_summary();
    // Last, so that a run's final lines say what its energy error is.
    pcout << EnergyLedger::describe_energy_change(ledger.totals(communicator),
                                                  initial_energy,
                                                  summary.final_energy,
                                                  energy_scale);
    return summary;
  }


  template <int dim>
  const MaterialPoints<dim> &
  Simulator<dim>::material_points() const
  {
    return points;
  }


  template <int dim>
  EnergyBalance<dim>
  Simulator<dim>::energy_balance() const
  {
    return compute_energy_balance(
      points, grains, materials, prm.grain_material, communicator);
  }


  template <int dim>
  StressHistogram
  Simulator<dim>::stress_histogram() const
  {
    const parameters::StressDiagnostics &sd = prm.stress_diagnostics;
    return measure_stress_histogram(points,
                                    sd.histogram_bins,
                                    sd.histogram_maximum,
                                    sd.threshold);
  }


  template <int dim>
  typename ParticleGridTransfer<dim>::ContactFields
  Simulator<dim>::contact_fields() const
  {
    using Fields = typename ParticleGridTransfer<dim>::ContactFields;
    const bool gap =
      (contact && prm.contact.detection == parameters::ContactDetection::gap) ||
      prm.boundary.wall_detection == parameters::ContactDetection::gap;
    return gap ? Fields::normals_and_offsets :
                 (contact ? Fields::normals : Fields::none);
  }


  template <int dim>
  double
  Simulator<dim>::current_time() const
  {
    return time;
  }


  template class Simulator<2>;
  template class Simulator<3>;
} // namespace gmpm
