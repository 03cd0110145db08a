#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/integrators/explicit_leapfrog.h>
#include <gmpm/integrators/implicit_theta.h>
#include <gmpm/io/grid_frame.h>
#include <gmpm/io/particle_frame.h>
#include <gmpm/parameters/pattern_tools.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>

namespace gmpm
{
  namespace
  {
    std::vector<StatisticsFile::Column>
    statistics_columns(const unsigned int dim)
    {
      std::vector<StatisticsFile::Column> columns = {
        {"step", "time step number n"},
        {"time", "simulated time t^n (s)"},
        {"dt", "time step that led to this row (s); 0 in the first row"},
        {"particle_kinetic_energy",
         "k = sum_p m_p v_p^2 / 2, Eq. (28) (J; J/m in 2D)"},
        {"grid_kinetic_energy",
         "K = sum_gi m_gi v_gi^2 / 2, lumped grid mass, K <= k (J; J/m)"},
        {"strain_energy",
         "s = sum_p V_p e_e,p : T : e_e,p / 2, Eq. (78), with the elastic "
         "strain e_e (J; J/m)"},
        {"total_energy", "E = k + s (J; J/m)"},
        {"relative_energy_change",
         "(E - E^0) / E_s (-), E_s = E^0, or the largest E so far when "
         "E^0 = 0"}};
      const char *axis[] = {"x", "y", "z"};
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(
          {std::string("momentum_") + axis[d],
           std::string("sum_p m_p v_p,") + axis[d] + " (kg m/s; kg/s in 2D)"});
      columns.push_back({"n_points", "number of material points"});
      columns.push_back(
        {"wall_nodes",
         "grain nodes whose approach to a wall was removed in the step "
         "leading to this row, Eq. (51)"});
      columns.push_back(
        {"contact_nodes",
         "grid nodes where a grain-grain contact correction acted in the "
         "step leading to this row, Eqs. (49)-(55)"});
      columns.push_back(
        {"normal_contact_work",
         "work of the normal contact corrections so far, Eq. (79); zero "
         "without volume weighting, unless moving walls or driven grains "
         "push (J; J/m)"});
      columns.push_back(
        {"friction_dissipation",
         "energy dissipated by grain-grain and wall friction so far, minus "
         "Eq. (82), >= 0 (J; J/m)"});
      columns.push_back(
        {"bond_work",
         "work of the corrections holding bonded grains together so far "
         "(J; J/m)"});
      columns.push_back({"bonded_pairs", "pairs of grains bonded now"});
      columns.push_back(
        {"debonded_pairs", "pairs whose bond broke so far, Eq. (12)"});
      columns.push_back(
        {"grain_dofs",
         "DoFs of all grains' velocity fields (footprints only)"});
      columns.push_back({"footprint_rebuilds",
                         "footprint (DoF) rebuilds of all grains so far"});
      columns.push_back(
        {"theta_dissipation",
         "energy removed by the theta - 1/2 term of Eq. (85) so far, >= 0 "
         "(J; J/m); zero for the explicit scheme"});
      columns.push_back(
        {"lumped_mass_dissipation",
         "energy removed by the lumped mass matrix so far, minus Eq. (84), "
         ">= 0 (J; J/m)"});
      columns.push_back({"dissipated_energy",
                         "theta_dissipation + lumped_mass_dissipation + "
                         "friction_dissipation + plastic_dissipation + "
                         "damping_dissipation (J; J/m)"});
      columns.push_back(
        {"energy_balance",
         "(E + dissipated_energy - normal_contact_work - bond_work - "
         "gravity_work - E^0) / E_s: zero if Eq. (85), the work of the "
         "normal and bond corrections and that of gravity account for "
         "every change of E; E_s as for relative_energy_change (-)"});
      columns.push_back(
        {"newton_iterations",
         "Newton iterations of the step leading to this row (all attempts)"});
      columns.push_back(
        {"linear_iterations", "GMRES iterations of that step (all attempts)"});
      columns.push_back({"residual_evaluations",
                         "evaluations of the residual (105) in that step, "
                         "preconditioner included"});
      columns.push_back(
        {"nonlinear_residual",
         "||F||_2 / F_scale at the end of that step, Eq. (96)"});
      columns.push_back({"dt_halvings", "halvings of dt in that step (8.2)"});
      columns.push_back(
        {"plastic_dissipation",
         "energy dissipated by plastic flow so far, minus Eq. (83), >= 0 "
         "(J; J/m)"});
      columns.push_back(
        {"mean_stress_difference",
         "volume-weighted mean of the in-plane principal stress difference "
         "sigma_1 - sigma_2 over all points (Pa)"});
      columns.push_back({"max_stress_difference",
                         "largest sigma_1 - sigma_2 of any point (Pa)"});
      columns.push_back(
        {"fraction_above_threshold",
         "fraction of the grain area with sigma_1 - sigma_2 above 'Stress "
         "diagnostics/Stress threshold' (-)"});
      columns.push_back(
        {"damping_dissipation",
         "energy removed by the artificial damping so far (Time "
         "integration/Damping), >= 0 (J; J/m); included in "
         "dissipated_energy"});
      columns.push_back(
        {"gravity_work",
         "work of gravity on the grains that are not driven so far, "
         "g . sum_p m_p (x_p - x_p^0) (J; J/m); in energy_balance"});
      return columns;
    }
  } // namespace


  template <int dim>
  Simulator<dim>::Simulator(const parameters::RunParameters<dim> &parameters,
                            const MPI_Comm                        communicator)
    : prm(parameters)
    , communicator(communicator)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , timer(communicator, pcout, TimerOutput::summary, TimerOutput::wall_times)
    , grid(parameters.geometry,
           communicator,
           parameters.boundary.periodic_directions())
    , grid_nodes(grid)
    , materials(create_material_models<dim>(parameters.materials))
    , points(grid, n_state_variables(materials))
    , transfer(grid, grid_nodes, points, materials, parameters.grain_material)
    , prescribed_motion(parameters.grains)
    , contact(parameters.grains.grains.size() > 1 ?
                std::make_unique<GrainContact<dim>>(grid_nodes,
                                                    parameters.contact,
                                                    parameters.grain_material,
                                                    prescribed_motion) :
                nullptr)
    , walls(parameters.boundary)
  {
    if (prm.time.integrator == parameters::Integrator::implicit_theta)
      integrator =
        std::make_unique<ImplicitTheta<dim>>(transfer,
                                             contact.get(),
                                             walls,
                                             prescribed_motion,
                                             BodyForce<dim>(prm.time),
                                             grid.n_node_colours(),
                                             prm.implicit_solver,
                                             communicator,
                                             timer);
    else
      integrator = std::make_unique<ExplicitLeapfrog<dim>>(
        transfer,
        contact.get(),
        walls,
        prescribed_motion,
        BodyForce<dim>(prm.time),
        prm.time.explicit_stress_velocity,
        timer);
    for (unsigned int g = 0; g < prm.grains.grains.size(); ++g)
      grains.push_back(std::make_unique<GrainField<dim>>(
        grid, grid_nodes, prm.boundary, prm.contact.bonding()));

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
  Simulator<dim>::time_step(const double max_strain_rate) const
  {
    if (prm.time.time_step_control == parameters::TimeStepControl::fixed)
      return prm.time.fixed_time_step;
    double dx = std::numeric_limits<double>::max();
    for (unsigned int d = 0; d < dim; ++d)
      dx = std::min(dx, grid.cell_size()[d]);
    double s = 0;
    for (const auto &m : materials)
      s = std::max(s, m->wave_speed());
    double dt = prm.time.cfl_number * dx / s; // Eq. (122)
    if (prm.time.integrator == parameters::Integrator::implicit_theta)
      dt = std::min(prm.implicit_solver.max_time_step_factor * dt,
                    time_step_limit);
    if (max_strain_rate > 0) // Eqs. (119), (123)
      dt = std::min(dt, prm.time.max_strain_increment / max_strain_rate);
    return dt;
  }


  template <int dim>
  std::vector<double>
  Simulator<dim>::statistics_row(const unsigned int        step,
                                 const double              time,
                                 const double              dt,
                                 const EnergyBalance<dim> &energy,
                                 const StepReport         &report) const
  {
    const double        E   = energy.total();
    std::vector<double> row = {double(step),
                               time,
                               dt,
                               energy.particle_kinetic,
                               energy.grid_kinetic,
                               energy.strain,
                               E,
                               energy_scale > 0 ?
                                 (E - initial_energy) / energy_scale :
                                 0.};
    for (unsigned int d = 0; d < dim; ++d)
      row.push_back(energy.momentum[d]);
    row.push_back(double(energy.n_points));
    const std::vector<double> local = {double(report.walls.n_contact_nodes),
                                       double(
                                         report.grain_contact.n_contact_nodes),
                                       accumulated_contact.normal_work,
                                       accumulated_contact.friction_work,
                                       accumulated_contact.bond_work};
    std::vector<double>       sums(local.size());
    Utilities::MPI::sum(local, communicator, sums);
    row.push_back(sums[0]);
    row.push_back(sums[1]);
    row.push_back(sums[2]);
    row.push_back(-sums[3]);
    row.push_back(sums[4]);
    row.push_back(contact ? contact->n_bonded_pairs() : 0.);
    row.push_back(contact ? contact->n_debonded_pairs() : 0.);
    double dofs = 0, rebuilds = 0;
    for (const auto &grain : grains)
      {
        dofs += grain->n_dofs();
        rebuilds += grain->n_rebuilds();
      }
    row.push_back(dofs);
    row.push_back(rebuilds);
    const double theta_dissipation =
      Utilities::MPI::sum(accumulated_theta_dissipation, communicator);
    const double lumped_mass_dissipation =
      Utilities::MPI::sum(accumulated_lumped_mass_dissipation, communicator);
    const double plastic_dissipation =
      Utilities::MPI::sum(accumulated_plastic_dissipation, communicator);
    const double damping_dissipation =
      Utilities::MPI::sum(accumulated_damping_dissipation, communicator);
    const double dissipated = theta_dissipation + lumped_mass_dissipation -
                              sums[3] + plastic_dissipation +
                              damping_dissipation;
    row.push_back(theta_dissipation);
    row.push_back(lumped_mass_dissipation);
    row.push_back(dissipated);
    // sums[2], sums[4]: work of the normal and bond corrections so far.
    const double gravity_work =
      Utilities::MPI::sum(accumulated_gravity_work, communicator);
    row.push_back(energy_scale > 0 ? (E + dissipated - sums[2] - sums[4] -
                                      gravity_work - initial_energy) /
                                       energy_scale :
                                     0.);
    row.push_back(report.solver.newton_iterations);
    row.push_back(report.solver.linear_iterations);
    row.push_back(report.solver.residual_evaluations);
    row.push_back(report.solver.relative_residual);
    row.push_back(report.failed_attempts.size());
    row.push_back(plastic_dissipation);
    const StressHistogram stress = stress_histogram();
    row.push_back(stress.mean());
    row.push_back(stress.maximum());
    row.push_back(stress.fraction_above_threshold());
    row.push_back(damping_dissipation);
    row.push_back(gravity_work);
    return row;
  }


  template <int dim>
  void
  Simulator<dim>::write_frames(const double time)
  {
    if (particle_series)
      particle_series->write_frame(
        ParticleFrame<dim>(points,
                           materials,
                           prm.grain_material,
                           prm.stress_diagnostics.fringe_order),
        time);
    {
      const parameters::StressDiagnostics &sd        = prm.stress_diagnostics;
      const StressHistogram                histogram = stress_histogram();
      std::ostringstream                   name, description;
      name << prm.output.directory << "/stress_histogram." << std::setw(4)
           << std::setfill('0') << n_frames << ".txt";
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
                                         "/stress_histogram_accumulated.txt",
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
    statistics->write_row(statistics_row(step, time, dt, energy, report));
    if (grain_statistics)
      grain_statistics->write(step,
                              time,
                              measure_grain_motion(points, grains.size()));
  }


  template <int dim>
  RunSummary
  Simulator<dim>::run()
  {
    initialize();
    while (advance())
      ;
    return finish();
  }


  template <int dim>
  void
  Simulator<dim>::initialize()
  {
    const std::string &dir = prm.output.directory;
    if (Utilities::MPI::this_mpi_process(communicator) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(communicator);

    statistics =
      std::make_unique<StatisticsFile>(dir + "/" + prm.output.statistics_file,
                                       statistics_columns(dim),
                                       prm.output.statistics_precision,
                                       communicator);
    const bool vtu = prm.output.output_interval > 0;
    if (vtu && prm.output.write_particles)
      particle_series =
        std::make_unique<VtuSeries>(dir, "particles", communicator);
    if (vtu && prm.output.write_grid)
      grid_series = std::make_unique<VtuSeries>(dir, "grid", communicator);

    pcout << "gmpm: " << dim << "D, "
          << grid.triangulation().n_global_active_cells() << " cells, "
          << grains.size() << " grain(s), " << points.n_global_points()
          << " material points, "
          << Utilities::MPI::n_mpi_processes(communicator)
          << " MPI rank(s); writing to " << dir << std::endl;

    start         = std::chrono::steady_clock::now();
    last_progress = start;
    {
      TimerOutput::Scope t(timer, "locate and particles to grid");
      transfer.locate(grains);
      transfer.particles_to_grid(grains, contact != nullptr);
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
          transfer.particles_to_grid(grains, contact != nullptr);
        }
    }
    const EnergyBalance<dim> initial    = energy_balance();
    initial_energy                      = initial.total();
    max_energy                          = 0;
    energy_scale                        = 0;
    accumulated_contact                 = ContactLedger();
    accumulated_theta_dissipation       = 0;
    accumulated_lumped_mass_dissipation = 0;
    accumulated_plastic_dissipation     = 0;
    accumulated_damping_dissipation     = 0;
    accumulated_gravity_work            = 0;
    n_frames                            = 0;
    accumulated_histogram.reset();
    time_step_limit = std::numeric_limits<double>::infinity();
    if (prm.output.write_grain_statistics)
      grain_statistics =
        std::make_unique<GrainStatistics<dim>>(dir + "/grain_statistics",
                                               prm.output.statistics_precision,
                                               communicator);
    time = 0;
    step = 0;
    write_statistics(0., initial, StepReport());
    if (vtu)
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
                         0};
    next_output = prm.output.output_interval;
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
      dt = time_step(transfer.max_strain_rate(grains));
    }
    if (time + dt > end_time - time_eps)
      dt = end_time - time;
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
    // After halvings dt grows back by at most a factor 2 per step.
    time_step_limit =
      2 * (report.failed_attempts.empty() ? time_step_limit : dt);
    accumulated_theta_dissipation += report.theta_dissipation;
    accumulated_lumped_mass_dissipation += report.lumped_mass_dissipation;
    accumulated_plastic_dissipation += report.plastic_dissipation;
    accumulated_damping_dissipation += report.damping_dissipation;
    accumulated_gravity_work += report.gravity_work;
    summary.newton_iterations += report.solver.newton_iterations;
    summary.linear_iterations += report.solver.linear_iterations;
    summary.residual_evaluations += report.solver.residual_evaluations;
    summary.halvings += report.failed_attempts.size();
    accumulated_contact.normal_work +=
      report.grain_contact.normal_work + report.walls.normal_work;
    accumulated_contact.friction_work +=
      report.grain_contact.friction_work + report.walls.friction_work;
    accumulated_contact.bond_work += report.grain_contact.bond_work;
    time += dt;
    ++step;
    const bool finished =
      time >= end_time - time_eps ||
      (prm.time.max_steps > 0 && step >= prm.time.max_steps);
    {
      TimerOutput::Scope t(timer, "locate and particles to grid");
      transfer.locate(grains);
      transfer.particles_to_grid(grains, contact != nullptr);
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
    if (prm.output.output_interval > 0 &&
        (finished || time >= next_output - time_eps))
      {
        TimerOutput::Scope t(timer, "output");
        write_frames(time);
        while (next_output <= time + time_eps)
          next_output += prm.output.output_interval;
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
              << t * (end_time - time) / time << " s" << std::endl;
      }
    return !finished;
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
    pcout << "Finished: " << step << " steps to t = " << std::setprecision(6)
          << time
          << " s; max |E - E0|/E_s = " << summary.max_relative_energy_change
          << "; " << double(summary.n_points) * step / summary.loop_seconds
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
            << ", dt halvings " << summary.halvings << std::endl;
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
                                    materials,
                                    prm.grain_material,
                                    sd.histogram_bins,
                                    sd.histogram_maximum,
                                    sd.threshold);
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
