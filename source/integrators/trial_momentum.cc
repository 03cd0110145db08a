#include <gmpm/integrators/trial_momentum.h>

namespace gmpm
{
  template <int dim>
  StepReport
  corrected_trial_momentum(
    const double                                   step,
    const Tensor<1, dim>                          &gravity,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    GrainContact<dim>                             *contact,
    const Walls<dim>                              &walls,
    const PrescribedMotion<dim>                   &prescribed_motion,
    const typename GrainContact<dim>::Evaluation   evaluation,
    ContactDecisions                              *decisions,
    TimerOutput                                   *timer)
  {
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        GrainField<dim> &grain = *grains[g];
        const auto      &m     = grain.mass();
        const auto      &p     = grain.momentum();
        const auto      &f     = grain.force();
        auto            &p1    = grain.new_momentum();
        // Eqs. (41), (47) with f = 0. Owned DoFs are numbered node by node,
        // components consecutively.
        for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
          p1.local_element(i) =
            p.local_element(i) +
            step * (f.local_element(i) + m.local_element(i) * gravity[i % dim]);
        if (prescribed_motion.is_driven(g))
          prescribed_motion.impose(g, grain, p1);
        p1.update_ghost_values();
      }

    StepReport report;
    if (contact)
      {
        std::unique_ptr<TimerOutput::Scope> scope;
        if (timer)
          scope = std::make_unique<TimerOutput::Scope>(*timer, "grain contact");
        report.grain_contact = contact->apply(grains, evaluation, decisions);
      }
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (!prescribed_motion.is_driven(g))
        report.walls +=
          walls.apply(*grains[g], grains[g]->new_momentum(), decisions);
    return report;
  }


  template StepReport
  corrected_trial_momentum<2>(const double,
                              const Tensor<1, 2> &,
                              std::vector<std::unique_ptr<GrainField<2>>> &,
                              GrainContact<2> *,
                              const Walls<2> &,
                              const PrescribedMotion<2> &,
                              const GrainContact<2>::Evaluation,
                              ContactDecisions *,
                              TimerOutput *);
  template StepReport
  corrected_trial_momentum<3>(const double,
                              const Tensor<1, 3> &,
                              std::vector<std::unique_ptr<GrainField<3>>> &,
                              GrainContact<3> *,
                              const Walls<3> &,
                              const PrescribedMotion<3> &,
                              const GrainContact<3>::Evaluation,
                              ContactDecisions *,
                              TimerOutput *);
} // namespace gmpm
