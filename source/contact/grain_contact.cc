#include <gmpm/contact/coulomb_friction.h>
#include <gmpm/contact/grain_contact.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  template <int dim>
  GrainContact<dim>::GrainContact(
    const GridNodes<dim>            &grid_nodes,
    const parameters::Contact       &parameters,
    const std::vector<unsigned int> &grain_material,
    const PrescribedMotion<dim>     &prescribed_motion,
    const double                     cell_crossing_time)
    : grid_nodes(grid_nodes)
    , parameters(parameters)
    , grain_material(grain_material)
    , prescribed_motion(prescribed_motion)
    , relaxation_time(parameters.volume_weighting_time * cell_crossing_time)
    , bonding(parameters.bonding())
    , grains_at_node((grid_nodes.partitioner().locally_owned_size() +
                      grid_nodes.partitioner().n_ghost_indices()) /
                       dim,
                     0)
  {}


  template <int dim>
  ContactLedger
  GrainContact<dim>::apply(Grains           &grains,
                           const double      correction_time,
                           const Evaluation  evaluation,
                           ContactDecisions *decisions)
  {
    find_contact_nodes(grains);
    if (bonding && !bonds_formed)
      form_bonds();

    const unsigned int n_owned_grid_nodes =
      grid_nodes.partitioner().locally_owned_size() / dim;
    ContactLedger ledger;
    if (evaluation == Evaluation::trial_and_freeze)
      frozen_velocity.clear();
    unsigned int n_groups = 0;
    for (unsigned int begin = 0; begin < entries.size();)
      {
        const unsigned int end = node_group_end(begin);
        if (owned_here(grains, begin, end))
          {
            gather(grains, begin, end, evaluation, n_groups++, correction_time);
            if (correct(grains, evaluation, decisions))
              {
                if (entries[begin].node < n_owned_grid_nodes)
                  ++ledger.n_contact_nodes;
                redistribute(grains, evaluation, ledger);
              }
          }
        begin = end;
      }
    if (bonding && evaluation == Evaluation::final)
      break_bonds();
    broken.clear();
    return ledger;
  }


  template <int dim>
  void
  GrainContact<dim>::find_contact_nodes(const Grains &grains)
  {
    // Nodes where two or more grains have mass, as (node, grain, dof).
    auto for_each_grain_node = [&](const auto &action) {
      for (unsigned int g = 0; g < grains.size(); ++g)
        grains[g]->for_each_node_with_mass(
          [&](const unsigned int node, const unsigned int i) {
            action(node, g, i);
          });
    };
    for_each_grain_node([&](const unsigned int node,
                            unsigned int,
                            unsigned int) { ++grains_at_node[node]; });
    entries.clear();
    for_each_grain_node(
      [&](const unsigned int node, const unsigned int g, const unsigned int i) {
        if (grains_at_node[node] > 1)
          entries.push_back({node, g, i});
      });
    for_each_grain_node([&](const unsigned int node,
                            unsigned int,
                            unsigned int) { grains_at_node[node] = 0; });
    std::sort(entries.begin(),
              entries.end(),
              [](const Entry &a, const Entry &b) {
                return a.node < b.node ||
                       (a.node == b.node && a.grain < b.grain);
              });
  }


  template <int dim>
  bool
  GrainContact<dim>::owned_here(const Grains      &grains,
                                const unsigned int begin,
                                const unsigned int end) const
  {
    for (unsigned int e = begin; e < end; ++e)
      if (entries[e].dof <
          grains[entries[e].grain]->mass().locally_owned_size())
        return true;
    return false;
  }


  template <int dim>
  void
  GrainContact<dim>::gather(const Grains      &grains,
                            const unsigned int begin,
                            const unsigned int end,
                            const Evaluation   evaluation,
                            const unsigned int group_index,
                            const double       correction_time)
  {
    NodeGroup &g = group;
    g.begin      = begin;
    g.end        = end;
    g.grains.resize(end - begin);
    g.M           = 0;
    double volume = 0;
    g.normal_sum  = Tensor<1, dim>();
    g.driver      = -1;
    Tensor<1, dim> P;
    for (unsigned int k = 0; k < g.grains.size(); ++k)
      {
        const Entry     &e     = entries[begin + k];
        GrainField<dim> &grain = *grains[e.grain];
        GrainAtNode     &l     = g.grains[k];
        l.m                    = grain.mass().local_element(e.dof);
        for (unsigned int d = 0; d < dim; ++d)
          {
            l.p[d]      = grain.new_momentum().local_element(e.dof + d);
            l.normal[d] = grain.mass_gradient().local_element(e.dof + d);
            l.offset[d] = grain.mass_offset().local_element(e.dof + d);
          }
        if (prescribed_motion.is_driven(e.grain))
          g.driver = k;
        g.M += l.m;
        P += l.p;
        g.normal_sum += l.normal;
        volume += grain.point_volume().local_element(e.dof);
      }
    g.v_cm = (g.driver >= 0) ?
               prescribed_motion.velocity(entries[begin + g.driver].grain) :
               P / g.M; // Eq. (50)
    if (evaluation == Evaluation::trial_and_freeze)
      frozen_velocity.push_back(g.v_cm);
    else if (evaluation == Evaluation::frozen)
      {
        AssertThrow(group_index < frozen_velocity.size(), ExcInternalError());
        g.v_cm = frozen_velocity[group_index];
      }
    g.weight = 1.;
    if (parameters.volume_weighting)
      {
        double V_f = volume / grid_nodes.node_volume().local_element(
                                entries[begin].node * dim); // Eq. (55)
        if (!parameters.overlap_repulsion)
          V_f = std::min(V_f, 1.);
        // Backward Euler over s of d(approach)/dt = -V_f / ((1 - V_f) tau_V)
        // times the approach; V_f itself when s = tau_V (tau_V = 0: the
        // paper's V_f; V_f = 1: the full correction, also when s = 0).
        g.weight = (relaxation_time == 0 || V_f == 1.) ?
                     V_f :
                     V_f * correction_time /
                       ((1. - V_f) * relaxation_time + V_f * correction_time);
      }
  }


  template <int dim>
  bool
  GrainContact<dim>::correct(const Grains     &grains,
                             const Evaluation  evaluation,
                             ContactDecisions *decisions)
  {
    NodeGroup         &g         = group;
    const unsigned int n         = g.grains.size();
    bool               corrected = false;
    for (unsigned int k = 0; k < n; ++k)
      {
        GrainAtNode &l = g.grains[k];
        l.dp_normal = l.dp_friction = l.dp_bond = Tensor<1, dim>();
        if (prescribed_motion.is_driven(entries[g.begin + k].grain))
          continue;
        // Eq. (10) for a pair; against the other grains for more.
        const Tensor<1, dim> against = 2. * l.normal - g.normal_sum;
        const double         length  = against.norm();
        if (length == 0)
          continue;
        const Tensor<1, dim> n_g = against / length;
        const Tensor<1, dim> q   = l.p - l.m * g.v_cm; // m_g (v~_g - v~)
        const double         q_n = n_g * q;
        if (decide(decisions,
                   bonded_to_node(grains,
                                  g.begin,
                                  g.end,
                                  k,
                                  n_g,
                                  evaluation != Evaluation::start)))
          {
            // A bond prevents all relative motion.
            corrected = true;
            l.dp_bond = -q;
            continue;
          }
        if (parameters.detection == parameters::ContactDetection::gap &&
            !within_a_cell(k, n_g))
          continue;
        if (!decide(decisions, q_n > 0)) // Eq. (49)
          continue;
        corrected   = true;
        l.dp_normal = -g.weight * q_n * n_g; // Eq. (51)

        unsigned int other = (k == 0) ? 1 : 0;
        for (unsigned int h = 0; h < n; ++h)
          if (h != k && g.grains[h].m > g.grains[other].m)
            other = h;
        const double mu =
          parameters.friction[grain_material[entries[g.begin + k].grain]]
                             [grain_material[entries[g.begin + other].grain]];
        if (mu > 0)
          l.dp_friction =
            coulomb_friction(q - q_n * n_g, mu * g.weight * q_n, decisions);
      }
    return corrected;
  }


  template <int dim>
  void
  GrainContact<dim>::redistribute(Grains          &grains,
                                  const Evaluation evaluation,
                                  ContactLedger   &ledger)
  {
    const NodeGroup &g = group;
    // Eq. (11): no net momentum at the node, unless a driver takes it or
    // the grains are decoupled (114).
    Tensor<1, dim> sum_normal, sum_friction, sum_bond;
    if (g.driver < 0 && evaluation != Evaluation::frozen)
      for (const GrainAtNode &l : g.grains)
        {
          sum_normal += l.dp_normal;
          sum_friction += l.dp_friction;
          sum_bond += l.dp_bond;
        }
    for (unsigned int k = 0; k < g.grains.size(); ++k)
      {
        const GrainAtNode &l     = g.grains[k];
        const Entry       &e     = entries[g.begin + k];
        auto              &grain = *grains[e.grain];
        if (e.dof >= grain.mass().locally_owned_size())
          continue;
        const Tensor<1, dim> dp_normal = l.dp_normal - (l.m / g.M) * sum_normal;
        const Tensor<1, dim> dp_friction =
          l.dp_friction - (l.m / g.M) * sum_friction;
        const Tensor<1, dim> dp_bond = l.dp_bond - (l.m / g.M) * sum_bond;
        const Tensor<1, dim> dp      = dp_normal + dp_friction + dp_bond;
        const Tensor<1, dim> p_new   = l.p + dp;
        for (unsigned int d = 0; d < dim; ++d)
          {
            grain.new_momentum().local_element(e.dof + d) = p_new[d];
            ledger.add_impulse(e.grain * dim + d, dp[d]);
            if (g.driver >= 0)
              ledger.add_impulse(entries[g.begin + g.driver].grain * dim + d,
                                 -dp[d]);
          }
        // Work of the correction with the corrected velocity, Eqs. (79),
        // (81).
        ledger.normal_work += (p_new * dp_normal) / l.m;
        ledger.friction_work += (p_new * dp_friction) / l.m;
        ledger.bond_work += (p_new * dp_bond) / l.m;
      }
  }


  template <int dim>
  bool
  GrainContact<dim>::within_a_cell(const unsigned int    k,
                                   const Tensor<1, dim> &n_g) const
  {
    const auto    &local = group.grains;
    Tensor<1, dim> others_offset;
    double         others_mass = 0;
    for (unsigned int j = 0; j < local.size(); ++j)
      if (j != k)
        {
          others_offset += local[j].offset;
          others_mass += local[j].m;
        }
    if (others_mass == 0 || local[k].m == 0)
      return false;
    const Tensor<1, dim> &h      = grid_nodes.cell_size();
    double                extent = 0;
    for (unsigned int d = 0; d < dim; ++d)
      extent += n_g[d] * n_g[d] * h[d] * h[d];
    return (others_offset / others_mass - local[k].offset / local[k].m) * n_g <
           std::sqrt(extent);
  }


  template <int dim>
  void
  GrainContact<dim>::form_bonds()
  {
    std::vector<unsigned int> touching;
    for (unsigned int begin = 0; begin < entries.size();)
      {
        const unsigned int end = node_group_end(begin);
        for (unsigned int a = begin; a < end; ++a)
          for (unsigned int b = a + 1; b < end; ++b)
            if (bond_strength(entries[a].grain, entries[b].grain) > 0)
              {
                touching.push_back(entries[a].grain);
                touching.push_back(entries[b].grain);
              }
        begin = end;
      }
    for (const auto &pairs :
         Utilities::MPI::all_gather(communicator(), touching))
      for (unsigned int i = 0; i < pairs.size(); i += 2)
        bonds.insert({pairs[i], pairs[i + 1]});
    bonds_formed = true;
  }


  template <int dim>
  bool
  GrainContact<dim>::bonded_to_node(const Grains         &grains,
                                    const unsigned int    begin,
                                    const unsigned int    end,
                                    const unsigned int    k,
                                    const Tensor<1, dim> &normal,
                                    const bool            check_strength)
  {
    if (bonds.empty())
      return false;
    const Entry &e = entries[begin + k];
    for (unsigned int h = begin; h < end; ++h)
      {
        const Entry &other = entries[h];
        if (h == begin + k ||
            bonds.count({std::min(e.grain, other.grain),
                         std::max(e.grain, other.grain)}) == 0)
          continue;
        if (!check_strength)
          return true;
        // Eq. (12): the grain's normal traction n.sigma_g.n at the node.
        const GrainField<dim> &grain    = *grains[e.grain];
        double                 traction = 0;
        for (unsigned int d = 0; d < dim; ++d)
          for (unsigned int c = 0; c < dim; ++c)
            traction += normal[d] *
                        grain.stress_row(d).local_element(e.dof + c) *
                        normal[c];
        traction /= grain.mass().local_element(e.dof);
        if (traction < bond_strength(e.grain, other.grain))
          return true;
        broken.push_back(std::min(e.grain, other.grain));
        broken.push_back(std::max(e.grain, other.grain));
      }
    return false;
  }


  template <int dim>
  void
  GrainContact<dim>::break_bonds()
  {
    for (const auto &pairs : Utilities::MPI::all_gather(communicator(), broken))
      for (unsigned int i = 0; i < pairs.size(); i += 2)
        n_debonded += bonds.erase({pairs[i], pairs[i + 1]});
    broken.clear();
  }


  template <int dim>
  unsigned int
  GrainContact<dim>::node_group_end(const unsigned int begin) const
  {
    unsigned int end = begin;
    while (end < entries.size() && entries[end].node == entries[begin].node)
      ++end;
    return end;
  }


  template <int dim>
  double
  GrainContact<dim>::bond_strength(const unsigned int a,
                                   const unsigned int b) const
  {
    return parameters.bond_strength[grain_material[a]][grain_material[b]];
  }


  template <int dim>
  MPI_Comm
  GrainContact<dim>::communicator() const
  {
    return grid_nodes.partitioner().get_mpi_communicator();
  }


  template <int dim>
  unsigned int
  GrainContact<dim>::n_bonded_pairs() const
  {
    return bonds.size();
  }


  template <int dim>
  unsigned int
  GrainContact<dim>::n_debonded_pairs() const
  {
    return n_debonded;
  }


  template class GrainContact<2>;
  template class GrainContact<3>;
} // namespace gmpm
