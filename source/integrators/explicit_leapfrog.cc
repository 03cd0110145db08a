#include <gmpm/integrators/explicit_leapfrog.h>
#include <gmpm/integrators/trial_momentum.h>

namespace gmpm
{
  namespace
  {
    /** The explicit point update (44)-(46) is that of the theta scheme
     *  with theta = 1 from the constrained v^0. */
    constexpr double explicit_theta = 1.;
  } // namespace


  template <int dim>
  ExplicitLeapfrog<dim>::ExplicitLeapfrog(
    const StepContext<dim>                  &context,
    const parameters::ExplicitStressVelocity stress_velocity)
    : context(context)
    , stress_velocity(stress_velocity)
  {}


  template <int dim>
  StepReport
  ExplicitLeapfrog<dim>::step(const double time,
                              const double dt,
                              Grains      &grains)
  {
    using Evaluation = typename GrainContact<dim>::Evaluation;
    // Eq. (47) advances from a v^0 that meets the contact and wall
    // conditions at t^n, as v^1 of the previous step did; the lumped-mass
    // transfer (36)-(37) does not keep them, so they are imposed on v^0
    // (Eqs. (49)-(55) with f = 0) before v^0 sets the strain increment
    // (46). The points still take v^1 - v^0 of the unconstrained v^0 (43),
    // so they receive every correction of the step.
    // With 'transferred' (Eq. (46) read literally) v^0 is used as it is.
    // The constraint on v^0 stands for no time: with a volume-weighting
    // relaxation time only the final correction, over dt, removes a part
    // of the approach where V_f < 1 (GrainContact::apply()).
    context.set_time(time);
    StepReport start;
    if (stress_velocity == parameters::ExplicitStressVelocity::constrained)
      start =
        corrected_trial_momentum(context, 0., 0., grains, Evaluation::start);
    else
      for (auto &grain : grains)
        grain->new_momentum() = grain->momentum();
    for (auto &grain : grains)
      {
        grain->new_momentum().update_ghost_values();
        grain->velocity_from_momentum(grain->new_momentum(),
                                      grain->new_velocity());
      }

    context.set_time(time + dt);
    ParticleGridTransfer<dim> &transfer = context.transfer;
    const typename ParticleGridTransfer<dim>::InternalWork internal =
      transfer.internal_force(dt,
                              explicit_theta,
                              ParticleGridTransfer<dim>::PointUpdate::commit,
                              grains);

    StepReport report = corrected_trial_momentum(context,
                                                 dt,
                                                 dt,
                                                 grains,
                                                 Evaluation::final,
                                                 nullptr,
                                                 StartMomentum::constrained);
    report.grain_contact.add_work(start.grain_contact);
    report.walls.add_work(start.walls);
    report.dt                  = dt;
    report.plastic_dissipation = internal.plastic_dissipation;
    for (auto &grain : grains)
      {
        grain->new_momentum().update_ghost_values();
        grain->velocity_from_momentum(grain->new_momentum(),
                                      grain->new_velocity());
      }

    const typename ParticleGridTransfer<dim>::TransferEnergy energy =
      transfer.grid_to_particles(dt, explicit_theta, grains);
    report.lumped_mass_dissipation = energy.lumped_mass_decrement;
    report.gravity_work            = gravity_work(context.body_force,
                                       context.prescribed_motion,
                                       energy.mass_displacement);
    // Delta k = Delta K - L (Eq. (84)) exactly; what of Delta K the work of
    // the corrections and of gravity, the strain energy and the losses do
    // not account for is the energy the staggered update adds.
    const GridKineticEnergyChange dK =
      grid_kinetic_energy_change(context.prescribed_motion, grains);
    const ContactLedger &c   = report.grain_contact;
    const ContactLedger &w   = report.walls;
    report.driven_grain_work = dK.driven_grains;
    report.leapfrog_dissipation =
      -(dK.free_grains - (c.normal_work + c.friction_work + c.bond_work) -
        (w.normal_work + w.friction_work) + internal.strain_energy_change +
        report.plastic_dissipation + report.damping_dissipation -
        report.gravity_work);
    return report;
  }


  template class ExplicitLeapfrog<2>;
  template class ExplicitLeapfrog<3>;
} // namespace gmpm
