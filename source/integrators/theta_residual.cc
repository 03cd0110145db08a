#include <gmpm/integrators/theta_residual.h>
#include <gmpm/integrators/trial_momentum.h>
#include <gmpm/multilevel/coarse_particle_levels.h>
#include <gmpm/particles/point_properties.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <set>

namespace gmpm
{
  template <int dim>
  ThetaResidual<dim>::ThetaResidual(const StepContext<dim> &context,
                                    Grains                 &grains,
                                    const double            dt,
                                    const double            theta,
                                    const Coupling          coupling)
    : context(context)
    , grains(grains)
    , dt(dt)
    , theta(theta)
    , coupling(coupling)
    , grain_class(grains.size(), 0)
  {
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (!context.prescribed_motion.is_driven(g))
        {
          const auto &m = grains[g]->mass();
          for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
            if (m.local_element(i) > 0)
              unknowns.push_back({g, i});
        }
    if (coupling != Coupling::per_grain)
      colour_grains();
  }


  template <int dim>
  void
  ThetaResidual<dim>::colour_grains()
  {
    if (grains.empty())
      return;
    // (grid node, grain) for every node where a grain with unknowns has
    // mass, owned or ghost; grains listed together at a node are adjacent.
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (!context.prescribed_motion.is_driven(g))
        grains[g]->for_each_node_with_mass(
          [&](const unsigned int node, const unsigned int i) {
            node_grains.push_back({node, g, i});
          });
    std::sort(node_grains.begin(),
              node_grains.end(),
              [](const NodeGrain &a, const NodeGrain &b) {
                return a.node < b.node ||
                       (a.node == b.node && a.grain < b.grain);
              });
    std::vector<unsigned int> pairs;
    for (auto begin = node_grains.begin(); begin != node_grains.end();)
      {
        auto end = begin;
        while (end != node_grains.end() && end->node == begin->node)
          ++end;
        for (auto a = begin; a != end; ++a)
          for (auto b = a + 1; b != end; ++b)
            pairs.insert(pairs.end(), {a->grain, b->grain});
        begin = end;
      }
    std::vector<std::set<unsigned int>> neighbours(grains.size());
    for (const auto &received :
         Utilities::MPI::all_gather(grains[0]->mass().get_mpi_communicator(),
                                    pairs))
      for (unsigned int k = 0; k < received.size(); k += 2)
        {
          neighbours[received[k]].insert(received[k + 1]);
          neighbours[received[k + 1]].insert(received[k]);
        }
    // Greedy colouring in the order of the grains: the same on every rank.
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        std::set<unsigned int> taken;
        for (const unsigned int h : neighbours[g])
          if (h < g)
            taken.insert(grain_class[h]);
        unsigned int c = 0;
        while (taken.count(c) > 0)
          ++c;
        grain_class[g]  = c;
        n_grain_classes = std::max(n_grain_classes, c + 1);
      }
  }


  template <int dim>
  solvers::NonlinearSystem::Residual
  ThetaResidual<dim>::preconditioned_residual() const
  {
    switch (coupling)
      {
        case Coupling::contact:
          return Residual::linearized;
        case Coupling::contact_by_iterate:
          return Residual::uncorrected;
        default:
          return Residual::simplified;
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
        if (context.prescribed_motion.is_driven(g))
          context.prescribed_motion.impose_velocity(g, *grains[g], v);
      }
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      grains[unknowns[j].grain]->new_velocity().local_element(unknowns[j].dof) =
        x[j];
    for (auto &grain : grains)
      grain->distribute(grain->new_velocity());
  }


  template <int dim>
  double
  ThetaResidual<dim>::trial_internal_force(const double *x)
  {
    set_trial_velocity(x);
    const double volume_ratio =
      context.transfer
        .internal_force(dt,
                        theta,
                        ParticleGridTransfer<dim>::PointUpdate::trial,
                        grains)
        .min_volume_ratio;
    force_velocity.assign(x, x + unknowns.size());
    force_count = context.transfer.assembled_force_count();
    return volume_ratio;
  }


  template <int dim>
  void
  ThetaResidual<dim>::residual(const double *x, double *F, const Residual kind)
  {
    using Evaluation          = typename GrainContact<dim>::Evaluation;
    const double volume_ratio = trial_internal_force(x);
    if (kind == Residual::newton)
      newton_volume_ratio = volume_ratio;
    if (kind == Residual::uncorrected)
      uncorrected_trial_momentum(context, theta * dt, grains);
    else
      {
        const bool perturbed =
          kind == Residual::linearized || kind == Residual::simplified;
        decisions.start(perturbed ? ContactDecisions::Mode::replay :
                                    ContactDecisions::Mode::record);
        corrected_trial_momentum(context,
                                 theta * dt,
                                 theta * dt,
                                 grains,
                                 kind == Residual::newton ?
                                   Evaluation::trial_and_freeze :
                                 kind == Residual::simplified ?
                                   Evaluation::frozen :
                                   Evaluation::trial,
                                 &decisions);
      }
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
    const Unknown &u = unknowns[j];
    return grains[u.grain]->dof_colour(u.dof) +
           (coupling == Coupling::contact ?
              context.grid.n_node_colours() * dim * grain_class[u.grain] :
              0);
  }


  template <int dim>
  unsigned int
  ThetaResidual<dim>::n_colours() const
  {
    // With the frozen centre-of-mass velocity (114) grains decouple, so
    // every grain uses the same colours; coupled grains take their class's.
    return context.grid.n_node_colours() * dim *
           (coupling == Coupling::contact ? n_grain_classes : 1);
  }


  template <int dim>
  double
  ThetaResidual<dim>::fallback_diagonal(const unsigned int j) const
  {
    return grains[unknowns[j].grain]->mass().local_element(unknowns[j].dof);
  }


  template <int dim>
  unsigned int
  ThetaResidual<dim>::unknowns_per_node() const
  {
    return dim;
  }


  template <int dim>
  solvers::NonlinearSystem::Lattice
  ThetaResidual<dim>::lattice() const
  {
    Lattice l;
    l.dim = dim;
    for (unsigned int d = 0; d < dim; ++d)
      {
        l.n_cells[d]  = context.grid.n_cells_along(d);
        l.periodic[d] = context.grid.is_periodic(d);
        l.spacing[d]  = context.grid.cell_size()[d];
      }
    return l;
  }


  template <int dim>
  solvers::NonlinearSystem::Location
  ThetaResidual<dim>::location(const unsigned int j) const
  {
    const Unknown                       &u = unknowns[j];
    Location                             l{u.grain, {{0, 0, 0}}, u.dof % dim};
    const std::array<unsigned int, dim> &node =
      grains[u.grain]->dof_node_index(u.dof);
    std::copy(node.begin(), node.end(), l.node.begin());
    return l;
  }


  template <int dim>
  void
  ThetaResidual<dim>::number_unknowns()
  {
    if (grains.empty())
      return;
    const MPI_Comm     communicator = grains[0]->mass().get_mpi_communicator();
    const std::int64_t n_local_unknowns = unknowns.size();
    std::int64_t       offset           = 0;
    MPI_Exscan(
      &n_local_unknowns, &offset, 1, MPI_INT64_T, MPI_SUM, communicator);
    if (Utilities::MPI::this_mpi_process(communicator) == 0)
      offset = 0;
    // Global index + 1 and colour + 1 on the owned unknowns; distribute()
    // hands them to ghosts and periodic images, 0 stays "no unknown".
    std::vector<typename GrainField<dim>::Vector> index(grains.size()),
      colour(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        index[g].reinit(grains[g]->mass());
        colour[g].reinit(grains[g]->mass());
      }
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      {
        const Unknown &u                     = unknowns[j];
        index[u.grain].local_element(u.dof)  = double(offset + j + 1);
        colour[u.grain].local_element(u.dof) = this->colour(j) + 1.;
      }
    unknown_index.resize(grains.size());
    unknown_colour.resize(grains.size());
    point_stencils.resize(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        grains[g]->distribute(index[g]);
        grains[g]->distribute(colour[g]);
        const unsigned int n_local =
          index[g].locally_owned_size() +
          index[g].get_partitioner()->n_ghost_indices();
        unknown_index[g].resize(n_local);
        unknown_colour[g].resize(n_local);
        for (unsigned int i = 0; i < n_local; ++i)
          {
            unknown_index[g][i]  = std::int64_t(index[g].local_element(i)) - 1;
            unknown_colour[g][i] = int(colour[g].local_element(i)) - 1;
          }
        point_stencils[g] = context.transfer.point_stencils(grains, g);
      }
  }


  template <int dim>
  void
  ThetaResidual<dim>::jacobian_entries(const unsigned int        c,
                                       const double             *difference,
                                       std::vector<MatrixEntry> &entries)
  {
    if (unknown_index.size() != grains.size())
      number_unknowns();
    std::vector<typename GrainField<dim>::Vector> column(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      column[g].reinit(grains[g]->mass());
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      column[unknowns[j].grain].local_element(unknowns[j].dof) = difference[j];
    std::vector<std::vector<bool>> done(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        grains[g]->distribute(column[g]);
        done[g].assign(unknown_index[g].size(), false);
      }
    // A row has one column of colour c: the point stencils around its
    // node find it once each, so a row is done after the first.
    const auto add = [&](const unsigned int row_grain,
                         const unsigned int row_dof,
                         const std::int64_t col) {
      const std::int64_t row = unknown_index[row_grain][row_dof];
      if (row < 0 || done[row_grain][row_dof])
        return;
      entries.push_back({row, col, column[row_grain].local_element(row_dof)});
      done[row_grain][row_dof] = true;
    };
    const unsigned int n_dofs = context.transfer.dofs_per_point();
    for (unsigned int g = 0; g < grains.size(); ++g)
      for (const unsigned int *dofs : point_stencils[g])
        for (unsigned int l = 0; l < n_dofs; ++l)
          if (unknown_colour[g][dofs[l]] == int(c))
            for (unsigned int k = 0; k < n_dofs; ++k)
              {
                const std::int64_t col = unknown_index[g][dofs[l]];
                add(g, dofs[k], col);
                // With contact coupling, the same node and component of
                // every other grain that has mass there with g (at a
                // periodic node, through the image of the node).
                if (coupling != Coupling::contact ||
                    grains[g]->mass().local_element(dofs[k]) <= 0)
                  continue;
                const auto group =
                  grains_at_node(grains[g]->local_to_grid()[dofs[k]] / dim);
                for (auto other = group.first; other != group.second; ++other)
                  if (other->grain != g)
                    add(other->grain, other->dof + dofs[k] % dim, col);
              }
  }


  template <int dim>
  auto
  ThetaResidual<dim>::grains_at_node(const unsigned int node) const
    -> std::pair<typename std::vector<NodeGrain>::const_iterator,
                 typename std::vector<NodeGrain>::const_iterator>
  {
    return std::equal_range(node_grains.begin(),
                            node_grains.end(),
                            NodeGrain{node, 0, 0},
                            [](const NodeGrain &a, const NodeGrain &b) {
                              return a.node < b.node;
                            });
  }


  template <int dim>
  void
  ThetaResidual<dim>::correction_jacobian(const std::vector<double> &x,
                                          const double               b,
                                          const double               v_char,
                                          std::vector<MatrixEntry>  &entries)
  {
    using Evaluation = typename GrainContact<dim>::Evaluation;
    using Vector     = typename GrainField<dim>::Vector;
    if (unknown_index.size() != grains.size())
      number_unknowns();
    trial_internal_force(x.data());
    uncorrected_trial_momentum(context, theta * dt, grains);
    std::vector<Vector> uncorrected(grains.size()), corrected(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      uncorrected[g] = grains[g]->new_momentum();
    // The corrections (49)-(55) and the walls on the newton evaluation's
    // branch: linear in the trial momenta, but for the direction of slip.
    const auto correct = [&]() {
      decisions.start(ContactDecisions::Mode::replay);
      StepReport ledgers;
      correct_trial_momentum(
        context, theta * dt, grains, Evaluation::trial, &decisions, ledgers);
    };
    correct();
    for (unsigned int g = 0; g < grains.size(); ++g)
      corrected[g] = grains[g]->new_momentum();

    // The step: b times the mean |m v~| + v_char m of the unknowns, the
    // momentum form of Eq. (102).
    double local[2] = {0, double(unknowns.size())};
    for (const Unknown &u : unknowns)
      local[0] += std::abs(uncorrected[u.grain].local_element(u.dof)) +
                  v_char * grains[u.grain]->mass().local_element(u.dof);
    double global[2];
    Utilities::MPI::sum(ArrayView<const double>(local, 2),
                        context.grid.triangulation().get_communicator(),
                        ArrayView<double>(global, 2));
    if (global[1] == 0)
      return;
    const double eps = b * global[0] / global[1];

    // The corrections act node by node and grains at one node have
    // different classes: perturbing one class and component everywhere
    // gives one column of C per node, that of the node's grain of class c.
    for (unsigned int c = 0; c < n_grain_classes; ++c)
      for (unsigned int d = 0; d < dim; ++d)
        {
          for (unsigned int g = 0; g < grains.size(); ++g)
            grains[g]->new_momentum() = uncorrected[g];
          for (const Unknown &u : unknowns)
            if (grain_class[u.grain] == c && u.dof % dim == d)
              grains[u.grain]->new_momentum().local_element(u.dof) += eps;
          for (auto &grain : grains)
            grain->new_momentum().update_ghost_values();
          correct();
          for (const Unknown &u : unknowns)
            {
              const double D =
                (grains[u.grain]->new_momentum().local_element(u.dof) -
                 corrected[u.grain].local_element(u.dof)) /
                eps;
              if (D == 0)
                continue;
              std::int64_t column = -1;
              const auto   group =
                grains_at_node(grains[u.grain]->local_to_grid()[u.dof] / dim);
              for (auto other = group.first; other != group.second; ++other)
                if (grain_class[other->grain] == c)
                  column = unknown_index[other->grain][other->dof + d];
              AssertThrow(column >= 0,
                          ExcMessage("Internal error: a contact correction "
                                     "couples unknowns of different nodes."));
              entries.push_back({unknown_index[u.grain][u.dof], column, D});
            }
        }
  }


  template <int dim>
  std::unique_ptr<solvers::CoarseLevels>
  ThetaResidual<dim>::coarse_levels(const unsigned int n_levels)
  {
    using Levels = CoarseParticleLevels<dim>;
    using PP     = PointProperties<dim>;
    std::vector<typename Levels::FinePoint> points;
    context.transfer.for_each_point(
      grains,
      [&](const unsigned int                   grain,
          const std::array<unsigned int, dim> &cell,
          const Point<dim>                    &xi,
          const double                        *q) {
        if (!context.prescribed_motion.is_driven(grain))
          points.push_back({grain,
                            cell,
                            xi,
                            q[PP::mass],
                            q[PP::volume],
                            PP::get_tensor(q, PP::stress)});
      });
    std::vector<typename Levels::Elasticity> elasticity(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        const MaterialModel<dim> &material = context.transfer.material(g);
        const double              mu       = material.shear_modulus();
        elasticity[g] = {material.bulk_modulus() - 2. / 3. * mu, mu};
      }
    std::vector<Location> locations(unknowns.size());
    std::vector<double>   mass(unknowns.size());
    for (unsigned int j = 0; j < unknowns.size(); ++j)
      {
        locations[j] = location(j);
        mass[j]      = fallback_diagonal(j);
      }
    return std::make_unique<Levels>(
      points,
      elasticity,
      lattice(),
      locations,
      mass,
      theta * dt,
      n_levels,
      context.grid.triangulation().get_communicator());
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
  ThetaResidual<dim>::min_volume_ratio() const
  {
    return grains.empty() ?
             newton_volume_ratio :
             Utilities::MPI::min(newton_volume_ratio,
                                 grains[0]->mass().get_mpi_communicator());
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
    using Transfer = ParticleGridTransfer<dim>;
    // The grid force of the last evaluation is that of x if no other has
    // been assembled since (NOX evaluates the residual at the solution
    // last): then only the points are visited.
    const bool same_force =
      force_count == context.transfer.assembled_force_count() &&
      force_velocity == x;
    const bool keep =
      Utilities::MPI::min(same_force ? 1u : 0u,
                          context.grid.triangulation().get_communicator()) == 1;
    set_trial_velocity(x.data());
    const auto work =
      context.transfer.internal_force(dt,
                                      theta,
                                      Transfer::PointUpdate::commit,
                                      grains,
                                      keep ? Transfer::GridForce::keep :
                                             Transfer::GridForce::assemble);
    StepReport report =
      corrected_trial_momentum(context,
                               theta * dt,
                               theta * dt,
                               grains,
                               GrainContact<dim>::Evaluation::final);
    // Corrections of the momentum at n + theta: over the step, 1 / theta
    // of them, Eq. (41).
    report.grain_contact.scale(1. / theta);
    report.walls.scale(1. / theta);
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
