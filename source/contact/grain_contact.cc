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
    const PrescribedMotion<dim>     &prescribed_motion)
    : grid_nodes(grid_nodes)
    , parameters(parameters)
    , grain_material(grain_material)
    , prescribed_motion(prescribed_motion)
    , bonding(parameters.bonding())
    , grains_at_node((grid_nodes.partitioner().locally_owned_size() +
                      grid_nodes.partitioner().n_ghost_indices()) /
                       dim,
                     0)
  {}


  template <int dim>
  ContactLedger
  GrainContact<dim>::apply(Grains           &grains,
                           const Evaluation  evaluation,
                           ContactDecisions *decisions)
  {
    const auto decide = [decisions](const bool computed) {
      return decisions ? (*decisions)(computed) : computed;
    };
    // Nodes where two or more grains have mass, as (node, grain, dof).
    auto for_each_grain_node = [&](const auto &action) {
      for (unsigned int g = 0; g < grains.size(); ++g)
        {
          const auto                      &m       = grains[g]->mass();
          const std::vector<unsigned int> &to_grid = grains[g]->local_to_grid();
          const unsigned int               n =
            m.locally_owned_size() + m.get_partitioner()->n_ghost_indices();
          for (unsigned int i = 0; i < n; i += dim)
            if (m.local_element(i) > 0)
              action(to_grid[i] / dim, g, i);
        }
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

    if (bonding && !bonds_formed)
      form_bonds();

    const unsigned int n_owned_grid_nodes =
      grid_nodes.partitioner().locally_owned_size() / dim;
    const auto   &node_volume = grid_nodes.node_volume();
    ContactLedger ledger;

    struct Local
    {
      double         m;
      Tensor<1, dim> p;
      Tensor<1, dim> normal;
      /** sum_p m_p s_ip (x_p - x_i) of the grain. */
      Tensor<1, dim> offset;
      Tensor<1, dim> dp_normal;
      Tensor<1, dim> dp_friction;
      Tensor<1, dim> dp_bond;
    };
    std::vector<Local> local;
    // Gap check: grain k's material at the node (its mean position) and
    // that of the other grains there are less than one cell apart along
    // n_g, the cell's extent in that direction.
    const Tensor<1, dim> &h             = grid_nodes.cell_size();
    const auto            within_a_cell = [&local, &h](const unsigned int    k,
                                            const Tensor<1, dim> &n_g) {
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
      double extent = 0;
      for (unsigned int d = 0; d < dim; ++d)
        extent += n_g[d] * n_g[d] * h[d] * h[d];
      return (others_offset / others_mass - local[k].offset / local[k].m) *
               n_g <
             std::sqrt(extent);
    };
    if (evaluation == Evaluation::trial_and_freeze)
      frozen_velocity.clear();
    unsigned int n_groups = 0;

    for (unsigned int begin = 0; begin < entries.size();)
      {
        const unsigned int end = node_group_end(begin);
        const unsigned int n   = end - begin;

        bool any_owned = false;
        for (unsigned int e = begin; e < end; ++e)
          any_owned = any_owned ||
                      entries[e].dof <
                        grains[entries[e].grain]->mass().locally_owned_size();
        if (!any_owned)
          {
            begin = end;
            continue;
          }

        // Gather; centre-of-mass velocity (50), volume fraction (55).
        local.resize(n);
        double         M = 0, volume = 0;
        Tensor<1, dim> P, normal_sum;
        int            driver = -1;
        for (unsigned int k = 0; k < n; ++k)
          {
            const Entry     &e     = entries[begin + k];
            GrainField<dim> &grain = *grains[e.grain];
            Local           &l     = local[k];
            l.m                    = grain.mass().local_element(e.dof);
            for (unsigned int d = 0; d < dim; ++d)
              {
                l.p[d] = grain.new_momentum().local_element(e.dof + d);
                l.normal[d] =
                  grain.mass_gradient().local_element(e.dof + d); // Eq. (48)
                l.offset[d] = grain.mass_offset().local_element(e.dof + d);
              }
            if (prescribed_motion.is_driven(e.grain))
              driver = k;
            M += l.m;
            P += l.p;
            normal_sum += l.normal;
            volume += grain.point_volume().local_element(e.dof);
          }
        Tensor<1, dim> v_cm =
          (driver >= 0) ?
            prescribed_motion.velocity(entries[begin + driver].grain) :
            P / M;
        if (evaluation == Evaluation::trial_and_freeze)
          frozen_velocity.push_back(v_cm);
        else if (evaluation == Evaluation::frozen)
          {
            AssertThrow(n_groups < frozen_velocity.size(), ExcInternalError());
            v_cm = frozen_velocity[n_groups];
          }
        ++n_groups;
        const double V_f =
          parameters.volume_weighting ?
            volume / node_volume.local_element(entries[begin].node * dim) :
            1.;

        // Corrections (51)-(54) on momenta.
        Tensor<1, dim> sum_normal, sum_friction, sum_bond;
        bool           corrected = false;
        for (unsigned int k = 0; k < n; ++k)
          {
            Local &l    = local[k];
            l.dp_normal = l.dp_friction = l.dp_bond = Tensor<1, dim>();
            if (prescribed_motion.is_driven(entries[begin + k].grain))
              continue;
            // Eq. (10) for a pair; against the other grains for more.
            const Tensor<1, dim> against = 2. * l.normal - normal_sum;
            const double         length  = against.norm();
            if (length == 0)
              continue;
            const Tensor<1, dim> n_g = against / length;
            const Tensor<1, dim> q   = l.p - l.m * v_cm; // m_g (v~_g - v~)
            const double         q_n = n_g * q;
            if (decide(bonded_to_node(
                  grains, begin, end, k, n_g, evaluation != Evaluation::start)))
              {
                // A bond prevents all relative motion.
                corrected = true;
                l.dp_bond = -q;
                sum_bond += l.dp_bond;
                continue;
              }
            if (parameters.detection == parameters::ContactDetection::gap &&
                !within_a_cell(k, n_g))
              continue;
            if (!decide(q_n > 0)) // Eq. (49)
              continue;
            corrected   = true;
            l.dp_normal = -V_f * q_n * n_g; // Eq. (51)

            unsigned int other = (k == 0) ? 1 : 0;
            for (unsigned int h = 0; h < n; ++h)
              if (h != k && local[h].m > local[other].m)
                other = h;
            const double mu =
              parameters.friction[grain_material[entries[begin + k].grain]]
                                 [grain_material[entries[begin + other].grain]];
            const Tensor<1, dim> q_t     = q - q_n * n_g;
            const double         q_t_abs = q_t.norm();
            if (mu > 0) // Eqs. (52)-(54): mu' = min(mu, slip / approach)
              {
                if (!decide(mu * V_f * q_n < q_t_abs))
                  l.dp_friction = -q_t;
                else if (q_t_abs > 0)
                  l.dp_friction = -(mu * V_f * q_n) / q_t_abs * q_t;
              }
            sum_normal += l.dp_normal;
            sum_friction += l.dp_friction;
          }
        if (!corrected)
          {
            begin = end;
            continue;
          }
        if (entries[begin].node < n_owned_grid_nodes)
          ++ledger.n_contact_nodes;

        // Eq. (11): no net momentum at the node, unless a driver takes it
        // or the grains are decoupled (114).
        if (driver >= 0 || evaluation == Evaluation::frozen)
          sum_normal = sum_friction = sum_bond = Tensor<1, dim>();
        for (unsigned int k = 0; k < n; ++k)
          {
            Local       &l     = local[k];
            const Entry &e     = entries[begin + k];
            auto        &grain = *grains[e.grain];
            if (e.dof >= grain.mass().locally_owned_size())
              continue;
            l.dp_normal -= (l.m / M) * sum_normal;
            l.dp_friction -= (l.m / M) * sum_friction;
            l.dp_bond -= (l.m / M) * sum_bond;
            const Tensor<1, dim> dp = l.dp_normal + l.dp_friction + l.dp_bond;
            const Tensor<1, dim> p_new = l.p + dp;
            for (unsigned int d = 0; d < dim; ++d)
              {
                grain.new_momentum().local_element(e.dof + d) = p_new[d];
                ledger.add_impulse(e.grain * dim + d, dp[d]);
                if (driver >= 0)
                  ledger.add_impulse(entries[begin + driver].grain * dim + d,
                                     -dp[d]);
              }
            // Work of the correction with the corrected velocity, Eqs. (79),
            // (81).
            ledger.normal_work += (p_new * l.dp_normal) / l.m;
            ledger.friction_work += (p_new * l.dp_friction) / l.m;
            ledger.bond_work += (p_new * l.dp_bond) / l.m;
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
