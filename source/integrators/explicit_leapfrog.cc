#include <gmpm/integrators/explicit_leapfrog.h>
#include <gmpm/integrators/trial_momentum.h>

namespace gmpm
{
  template <int dim>
  ExplicitLeapfrog<dim>::ExplicitLeapfrog(
    ParticleGridTransfer<dim> &transfer,
    GrainContact<dim>         *contact,
    Walls<dim>                &walls,
    PrescribedMotion<dim>     &prescribed_motion,
    const Tensor<1, dim>      &gravity,
    TimerOutput               &timer)
    : transfer(transfer)
    , contact(contact)
    , walls(walls)
    , prescribed_motion(prescribed_motion)
    , gravity(gravity)
    , timer(timer)
  {}


  template <int dim>
  StepReport
  ExplicitLeapfrog<dim>::step(const double time,
                              const double dt,
                              Grains      &grains)
  {
    walls.set_time(time + dt);
    prescribed_motion.set_time(time + dt);
    const double plastic_dissipation =
      transfer
        .internal_force(dt,
                        1.,
                        ParticleGridTransfer<dim>::GridVelocity::current,
                        true,
                        grains)
        .plastic_dissipation;

    StepReport report =
      corrected_trial_momentum(dt,
                               gravity,
                               grains,
                               contact,
                               walls,
                               prescribed_motion,
                               GrainContact<dim>::Evaluation::final,
                               nullptr,
                               &timer);
    report.dt                  = dt;
    report.plastic_dissipation = plastic_dissipation;
    for (auto &grain : grains)
      {
        grain->new_momentum().update_ghost_values();
        grain->velocity_from_momentum(grain->new_momentum(),
                                      grain->new_velocity());
      }

    report.lumped_mass_dissipation =
      transfer.grid_to_particles(dt, 1., grains).lumped_mass_decrement;
    return report;
  }


  template class ExplicitLeapfrog<2>;
  template class ExplicitLeapfrog<3>;
} // namespace gmpm
