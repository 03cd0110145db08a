#include <gmpm/integrators/theta_residual.h>
#include <gmpm/integrators/trial_momentum.h>

#include <deal.II/base/mpi.h>

namespace gmpm
{
  template <int dim>
  ThetaResidual<dim>::ThetaResidual(
    ParticleGridTransfer<dim>   &transfer,
    GrainContact<dim>           *contact,
    const Walls<dim>            &walls,
    const PrescribedMotion<dim> &prescribed_motion,
    const BodyForce<dim>        &body_force,
    const unsigned int           n_node_colours,
    Grains                      &grains,
    const double                 dt,
    const double                 theta)
    : transfer(transfer)
    , contact(contact)
    , walls(walls)
    , prescribed_motion(prescribed_motion)
    , body_force(body_force)
    , n_node_colours(n_node_colours)
    , grains(grains)
    , dt(dt)
    , theta(theta)
  {
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (!prescribed_motion.is_driven(g))
        {
          const auto &m = grains[g]->mass();
          for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
            if (m.local_element(i) > 0)
              unknowns.push_back({g, i});
        }
  }


  template <int dim>
  unsigned int
  ThetaResidual<dim>::n_local_unknowns() const
  {
    return unknowns.size();
  }


  template <int dim>
  void
  ThetaResidual<dim>::set_trial_velocity(const double *x)
  {
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        auto &v = grains[g]->new_velocity();
        v       = 0;
        if (prescribed_motion.is_driven(g))
          {
            const auto           &m = grains[g]->mass();
            const Tensor<1, dim> &u = prescribed_motion.velocity(g);
            for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
              if (m.local_element(i) > 0)
                v.local_element(i) = u[i % dim];
          }
      }
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      grains[unknowns[j].grain]->new_velocity().local_element(unknowns[j].dof) =
        x[j];
    for (auto &grain : grains)
      grain->distribute(grain->new_velocity());
  }


  template <int dim>
  void
  ThetaResidual<dim>::residual(const double *x, double *F, const Residual kind)
  {
    using Evaluation = typename GrainContact<dim>::Evaluation;
    set_trial_velocity(x);
    transfer.internal_force(dt, theta, false, grains);
    const bool perturbed =
      kind == Residual::linearized || kind == Residual::simplified;
    decisions.start(perturbed ? ContactDecisions::Mode::replay :
                                ContactDecisions::Mode::record);
    corrected_trial_momentum(theta * dt,
                             body_force,
                             grains,
                             contact,
                             walls,
                             prescribed_motion,
                             kind == Residual::newton ?
                               Evaluation::trial_and_freeze :
                             kind == Residual::simplified ? Evaluation::frozen :
                                                            Evaluation::trial,
                             &decisions,
                             nullptr);
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      {
        GrainField<dim>   &grain = *grains[unknowns[j].grain];
        const unsigned int i     = unknowns[j].dof;
        F[j]                     = grain.mass().local_element(i) * x[j] -
               grain.new_momentum().local_element(i);
      }
  }


  template <int dim>
  unsigned int
  ThetaResidual<dim>::colour(const unsigned int j) const
  {
    return grains[unknowns[j].grain]->dof_colour(unknowns[j].dof);
  }


  template <int dim>
  unsigned int
  ThetaResidual<dim>::n_colours() const
  {
    // With the frozen centre-of-mass velocity (114) grains decouple, so
    // every grain uses the same colours.
    return n_node_colours * dim;
  }


  template <int dim>
  double
  ThetaResidual<dim>::fallback_diagonal(const unsigned int j) const
  {
    return grains[unknowns[j].grain]->mass().local_element(unknowns[j].dof);
  }


  template <int dim>
  std::vector<double>
  ThetaResidual<dim>::initial_guess() const
  {
    std::vector<double> x(unknowns.size());
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      x[j] =
        grains[unknowns[j].grain]->velocity().local_element(unknowns[j].dof);
    return x;
  }


  template <int dim>
  std::vector<unsigned int>
  ThetaResidual<dim>::unknown_layout() const
  {
    std::vector<unsigned int> layout;
    layout.reserve(2 * unknowns.size());
    for (const Unknown &u : unknowns)
      {
        layout.push_back(u.grain);
        layout.push_back(u.dof);
      }
    return layout;
  }


  template <int dim>
  bool
  ThetaResidual<dim>::has_layout(const std::vector<unsigned int> &layout) const
  {
    const bool same = layout == unknown_layout();
    return grains.empty() ||
           Utilities::MPI::min(same ? 1u : 0u,
                               grains[0]->mass().get_mpi_communicator()) == 1;
  }


  template <int dim>
  double
  ThetaResidual<dim>::total_mass() const
  {
    double mass = 0;
    for (const auto &grain : grains)
      for (unsigned int i = 0; i < grain->mass().locally_owned_size(); i += dim)
        mass += grain->mass().local_element(i);
    return Utilities::MPI::sum(mass,
                               grains.empty() ?
                                 MPI_COMM_SELF :
                                 grains[0]->mass().get_mpi_communicator());
  }


  template <int dim>
  StepReport
  ThetaResidual<dim>::commit(const std::vector<double> &x)
  {
    set_trial_velocity(x.data());
    const auto work = transfer.internal_force(dt, theta, true, grains);
    StepReport report =
      corrected_trial_momentum(theta * dt,
                               body_force,
                               grains,
                               contact,
                               walls,
                               prescribed_motion,
                               GrainContact<dim>::Evaluation::final,
                               nullptr,
                               nullptr);
    for (ContactLedger *ledger : {&report.grain_contact, &report.walls})
      {
        ledger->normal_work /= theta;
        ledger->friction_work /= theta;
        ledger->bond_work /= theta;
      }
    report.damping_dissipation /= theta;
    report.theta_dissipation   = work.elastic_stress_work;
    report.plastic_dissipation = work.plastic_dissipation;
    report.dt                  = dt;

    // The residual F = m x - m v~ at the solution sums, over a grain, to
    // that grain's share of the step's momentum error (the internal and
    // contact forces in m v~ sum to zero). Each grain's v^theta is x
    // shifted uniformly by - sum F / sum m per component, so the step
    // conserves momentum to round-off whatever the Newton tolerance, and
    // no node of small mass is moved by its own F / m. Then v^1 from
    // v^theta, Eq. (41).
    std::vector<double> sums(2 * dim * grains.size(), 0.);
    for (const Unknown &u : unknowns)
      {
        GrainField<dim> &grain = *grains[u.grain];
        const double     m     = grain.mass().local_element(u.dof);
        double *s = sums.data() + 2 * dim * u.grain + 2 * (u.dof % dim);
        s[0] += m * grain.new_velocity().local_element(u.dof) -
                grain.new_momentum().local_element(u.dof);
        s[1] += m;
      }
    if (!grains.empty())
      Utilities::MPI::sum(sums, grains[0]->mass().get_mpi_communicator(), sums);
    for (const Unknown &u : unknowns)
      {
        const double *s = sums.data() + 2 * dim * u.grain + 2 * (u.dof % dim);
        grains[u.grain]->new_velocity().local_element(u.dof) -= s[0] / s[1];
      }
    for (auto &grain : grains)
      {
        auto       &v  = grain->new_velocity();
        const auto &v0 = grain->velocity();
        for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
          v.local_element(i) =
            (v.local_element(i) - (1 - theta) * v0.local_element(i)) / theta;
        grain->distribute(v);
      }
    return report;
  }


  template class ThetaResidual<2>;
  template class ThetaResidual<3>;
} // namespace gmpm
