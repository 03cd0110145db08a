#include <gmpm/integrators/trial_momentum.h>

namespace gmpm
{
  template <int dim>
  StepReport
  uncorrected_trial_momentum(
    const StepContext<dim>                        &context,
    const double                                   step,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const StartMomentum                            start)
  {
    const BodyForce<dim>        &body_force        = context.body_force;
    const PrescribedMotion<dim> &prescribed_motion = context.prescribed_motion;
    StepReport                   report;
    const bool                   damped =
      body_force.damping != parameters::Damping::none && step > 0;
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        GrainField<dim> &grain = *grains[g];
        const auto      &m     = grain.mass();
        auto            &p1    = grain.new_momentum();
        const auto      &p =
          (start == StartMomentum::constrained) ? p1 : grain.momentum();
        const auto &f    = grain.force();
        const auto &v    = grain.new_velocity();
        const bool  damp = damped && !prescribed_motion.is_driven(g);
        // Eqs. (41), (47) with f = 0. Owned DoFs are numbered node by node,
        // components consecutively.
        for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
          {
            const double m_i = m.local_element(i);
            double f_i = f.local_element(i) + m_i * body_force.gravity[i % dim];
            if (damp)
              {
                const double v_i = v.local_element(i);
                const double f_d = body_force.damping_force(m_i, v_i);
                report.damping_dissipation -= step * f_d * v_i;
                f_i += f_d;
              }
            p1.local_element(i) = p.local_element(i) + step * f_i;
          }
        if (prescribed_motion.is_driven(g))
          prescribed_motion.impose(g, grain, p1);
        p1.update_ghost_values();
      }
    return report;
  }


  template <int dim>
  void
  correct_trial_momentum(
    const StepContext<dim>                        &context,
    const double                                   correction_time,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const typename GrainContact<dim>::Evaluation   evaluation,
    ContactDecisions                              *decisions,
    StepReport                                    &report)
  {
    using Evaluation = typename GrainContact<dim>::Evaluation;
    const PrescribedMotion<dim> &prescribed_motion = context.prescribed_motion;
    if (context.contact)
      {
        std::unique_ptr<TimerOutput::Scope> scope;
        if (evaluation == Evaluation::final || evaluation == Evaluation::start)
          scope = std::make_unique<TimerOutput::Scope>(context.timer,
                                                       "grain contact");
        report.grain_contact = context.contact->apply(grains,
                                                      correction_time,
                                                      evaluation,
                                                      decisions);
      }
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (!prescribed_motion.is_driven(g))
        report.walls += context.walls.apply(g,
                                            *grains[g],
                                            grains[g]->new_momentum(),
                                            decisions);
  }


  template <int dim>
  StepReport
  corrected_trial_momentum(
    const StepContext<dim>                        &context,
    const double                                   step,
    const double                                   correction_time,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const typename GrainContact<dim>::Evaluation   evaluation,
    ContactDecisions                              *decisions,
    const StartMomentum                            start)
  {
    StepReport report =
      uncorrected_trial_momentum(context, step, grains, start);
    correct_trial_momentum(
      context, correction_time, grains, evaluation, decisions, report);
    return report;
  }


  template <int dim>
  double
  gravity_work(const BodyForce<dim>              &body_force,
               const PrescribedMotion<dim>       &prescribed_motion,
               const std::vector<Tensor<1, dim>> &mass_displacement)
  {
    double work = 0;
    for (unsigned int g = 0; g < mass_displacement.size(); ++g)
      if (!prescribed_motion.is_driven(g))
        work += body_force.gravity * mass_displacement[g];
    return work;
  }


  template <int dim>
  GridKineticEnergyChange
  grid_kinetic_energy_change(
    const PrescribedMotion<dim>                         &prescribed_motion,
    const std::vector<std::unique_ptr<GrainField<dim>>> &grains)
  {
    GridKineticEnergyChange change;
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        const auto &m  = grains[g]->mass();
        const auto &v0 = grains[g]->velocity();
        const auto &v1 = grains[g]->new_velocity();
        double      dK = 0;
        for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
          dK += 0.5 * m.local_element(i) *
                (v1.local_element(i) * v1.local_element(i) -
                 v0.local_element(i) * v0.local_element(i));
        (prescribed_motion.is_driven(g) ? change.driven_grains :
                                          change.free_grains) += dK;
      }
    return change;
  }


  template StepReport
  corrected_trial_momentum<2>(const StepContext<2> &,
                              const double,
                              const double,
                              std::vector<std::unique_ptr<GrainField<2>>> &,
                              const GrainContact<2>::Evaluation,
                              ContactDecisions *,
                              const StartMomentum);
  template StepReport
  corrected_trial_momentum<3>(const StepContext<3> &,
                              const double,
                              const double,
                              std::vector<std::unique_ptr<GrainField<3>>> &,
                              const GrainContact<3>::Evaluation,
                              ContactDecisions *,
                              const StartMomentum);
  template StepReport
  uncorrected_trial_momentum<2>(const StepContext<2> &,
                                const double,
                                std::vector<std::unique_ptr<GrainField<2>>> &,
                                const StartMomentum);
  template StepReport
  uncorrected_trial_momentum<3>(const StepContext<3> &,
                                const double,
                                std::vector<std::unique_ptr<GrainField<3>>> &,
                                const StartMomentum);
  template void
  correct_trial_momentum<2>(const StepContext<2> &,
                            const double,
                            std::vector<std::unique_ptr<GrainField<2>>> &,
                            const GrainContact<2>::Evaluation,
                            ContactDecisions *,
                            StepReport &);
  template void
  correct_trial_momentum<3>(const StepContext<3> &,
                            const double,
                            std::vector<std::unique_ptr<GrainField<3>>> &,
                            const GrainContact<3>::Evaluation,
                            ContactDecisions *,
                            StepReport &);
  template double
  gravity_work<2>(const BodyForce<2> &,
                  const PrescribedMotion<2> &,
                  const std::vector<Tensor<1, 2>> &);
  template double
  gravity_work<3>(const BodyForce<3> &,
                  const PrescribedMotion<3> &,
                  const std::vector<Tensor<1, 3>> &);
  template GridKineticEnergyChange
  grid_kinetic_energy_change<2>(
    const PrescribedMotion<2> &,
    const std::vector<std::unique_ptr<GrainField<2>>> &);
  template GridKineticEnergyChange
  grid_kinetic_energy_change<3>(
    const PrescribedMotion<3> &,
    const std::vector<std::unique_ptr<GrainField<3>>> &);
} // namespace gmpm
