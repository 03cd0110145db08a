#include <gmpm/integrators/explicit_leapfrog.h>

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
    transfer.internal_force(
      dt, 1., ParticleGridTransfer<dim>::GridVelocity::current, true, grains);

    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        GrainField<dim> &grain = *grains[g];
        const auto      &m     = grain.mass();
        const auto      &p     = grain.momentum();
        const auto      &f     = grain.force();
        auto            &p1    = grain.new_momentum();
        // Eq. (47) in momentum form: no division by the nodal mass. Owned
        // DoFs are numbered node by node, components consecutively.
        for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
          p1.local_element(i) =
            p.local_element(i) +
            dt * (f.local_element(i) + m.local_element(i) * gravity[i % dim]);
        if (prescribed_motion.is_driven(g))
          prescribed_motion.impose(g, grain, p1);
        p1.update_ghost_values();
      }

    StepReport report;
    report.dt = dt;
    if (contact)
      {
        TimerOutput::Scope t(timer, "grain contact");
        report.grain_contact = contact->apply(grains);
      }
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        GrainField<dim> &grain = *grains[g];
        if (!prescribed_motion.is_driven(g))
          report.walls += walls.apply(grain, grain.new_momentum());
        grain.new_momentum().update_ghost_values();
        grain.velocity_from_momentum(grain.new_momentum(),
                                     grain.new_velocity());
      }

    report.lumped_mass_dissipation =
      transfer.grid_to_particles(dt, 1., grains).lumped_mass_decrement;
    return report;
  }


  template class ExplicitLeapfrog<2>;
  template class ExplicitLeapfrog<3>;
} // namespace gmpm
