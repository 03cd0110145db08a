#include <gmpm/multilevel/coarse_particle_levels.h>
#include <gmpm/transfer/q1_shape.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <cmath>
#include <tuple>

namespace gmpm
{
  namespace
  {
    /**
     * The cell of a coarse grid of @p n_cells cells that holds the point
     * @p X (in that grid's cells), and the point's position in it.
     */
    template <int dim>
    std::array<unsigned int, dim>
    cell_of(const Point<dim>                    &X,
            const std::array<unsigned int, dim> &n_cells,
            Point<dim>                          &xi)
    {
      std::array<unsigned int, dim> cell;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double c = std::floor(X[d]);
          cell[d] =
            c < 0 ? 0u : std::min(static_cast<unsigned int>(c), n_cells[d] - 1);
          xi[d] = X[d] - cell[d];
        }
      return cell;
    }


    /**
     * The owner of each key that some rank claims with a weight: the rank
     * with the largest weight, the lowest of them on a tie. Returns the
     * claimed keys in ascending order and their owners. Collective.
     */
    std::pair<std::vector<std::int64_t>, std::vector<unsigned int>>
    agree_on_owners(const std::vector<std::pair<std::int64_t, double>> &claims,
                    const MPI_Comm communicator)
    {
      if (Utilities::MPI::n_mpi_processes(communicator) == 1)
        {
          std::pair<std::vector<std::int64_t>, std::vector<unsigned int>>
            owners;
          for (const auto &claim : claims)
            owners.first.push_back(claim.first);
          owners.second.assign(claims.size(), 0);
          return owners;
        }
      struct Claim
      {
        std::int64_t key;
        double       weight;
        unsigned int rank;
      };
      std::vector<Claim> all;
      const auto gathered = Utilities::MPI::all_gather(communicator, claims);
      for (unsigned int r = 0; r < gathered.size(); ++r)
        for (const auto &[key, weight] : gathered[r])
          all.push_back({key, weight, r});
      std::sort(all.begin(), all.end(), [](const Claim &a, const Claim &b) {
        return a.key < b.key ||
               (a.key == b.key && (a.weight > b.weight ||
                                   (a.weight == b.weight && a.rank < b.rank)));
      });
      std::pair<std::vector<std::int64_t>, std::vector<unsigned int>> owners;
      for (const Claim &c : all)
        if (owners.first.empty() || owners.first.back() != c.key)
          {
            owners.first.push_back(c.key);
            owners.second.push_back(c.rank);
          }
      return owners;
    }
  } // namespace


  template <int dim>
  typename CoarseParticleLevels<dim>::Key
  CoarseParticleLevels<dim>::key(
    const unsigned int                   grain,
    const std::array<unsigned int, dim> &index) const
  {
    Key k = grain;
    for (unsigned int d = 0; d < dim; ++d)
      k = k * key_base + index[d];
    return k;
  }


  template <int dim>
  std::pair<unsigned int, std::array<unsigned int, dim>>
  CoarseParticleLevels<dim>::unpack(Key k) const
  {
    std::pair<unsigned int, std::array<unsigned int, dim>> result;
    for (unsigned int d = dim; d-- > 0;)
      {
        result.second[d] = k % key_base;
        k /= key_base;
      }
    result.first = k;
    return result;
  }


  template <int dim>
  CoarseParticleLevels<dim>::CoarseParticleLevels(
    const std::vector<FinePoint>                          &points,
    const std::vector<Elasticity>                         &grain_elasticity,
    const solvers::NonlinearSystem::Lattice               &lattice,
    const std::vector<solvers::NonlinearSystem::Location> &fine_unknowns,
    const std::vector<double>                             &fine_mass,
    const double                                           theta_dt,
    const unsigned int                                     n_levels,
    const MPI_Comm                                         communicator)
    : key_base(1)
    , elasticity(grain_elasticity)
    , theta_dt(theta_dt)
    , communicator(communicator)
  {
    std::array<unsigned int, dim> n_cells;
    Tensor<1, dim>                spacing;
    for (unsigned int d = 0; d < dim; ++d)
      {
        periodic[d] = lattice.periodic[d];
        n_cells[d]  = lattice.n_cells[d];
        spacing[d]  = lattice.spacing[d];
        key_base    = std::max<Key>(key_base, n_cells[d] + 1);
      }
    // Whether the grid of n cells coarsens by 2: at least 2 cells along
    // every direction, an even number along a periodic one.
    const auto coarsens = [&](const std::array<unsigned int, dim> &n) {
      for (unsigned int d = 0; d < dim; ++d)
        if (n[d] < 2 || (periodic[d] && n[d] % 2 != 0))
          return false;
      return true;
    };
    const auto coarsened = [&](const std::array<unsigned int, dim> &n) {
      std::array<unsigned int, dim> c;
      for (unsigned int d = 0; d < dim; ++d)
        c[d] = periodic[d] ? n[d] / 2 : (n[d] + 1) / 2;
      return c;
    };
    if (n_levels < 2 || !coarsens(n_cells))
      return;

    // Level 1: a particle per occupied cell of the run's grid and grain,
    // from the sums over its points; its rows below are the system's
    // unknowns on this rank.
    std::map<Key, Sums> sums;
    for (const FinePoint &p : points)
      {
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = p.cell[d] + p.xi[d];
        sums[key(p.grain, p.cell)].add(x, p.mass, p.volume, p.stress);
      }
    Rows below;
    for (const auto &u : fine_unknowns)
      {
        std::array<unsigned int, dim> node;
        std::copy(u.node.begin(), u.node.begin() + dim, node.begin());
        below.nodes.push_back(key(u.block, node));
        below.components.push_back(u.component);
      }
    below.mass = fine_mass;

    double scale = 1;
    while (true)
      {
        n_cells = coarsened(n_cells);
        scale *= 2;
        Level level;
        level.n_cells   = n_cells;
        level.scale     = scale;
        level.spacing   = scale * spacing;
        level.particles = particles_from(sums);
        discretize(level, below);
        levels.push_back(std::move(level));
        if (levels.size() + 1 >= n_levels || !coarsens(n_cells))
          break;
        // The next level's particles: one per cell of this level and grain.
        const Level &last = levels.back();
        sums.clear();
        for (const Particle &p : last.particles)
          {
            Point<dim> xi;
            const auto cell = cell_of<dim>(p.position / scale, n_cells, xi);
            sums[key(p.grain, cell)].add(p.position,
                                         p.mass,
                                         p.volume,
                                         p.stress);
          }
        below = Rows();
        for (unsigned int i = 0; i < last.mass.size(); ++i)
          {
            below.nodes.push_back(last.nodes[i / dim]);
            below.components.push_back(i % dim);
          }
        below.mass = last.mass;
      }

    for (unsigned int l = 1; l <= levels.size(); ++l)
      levels[l - 1].max_eigenvalue = estimate_max_eigenvalue(l);
  }


  template <int dim>
  std::vector<typename CoarseParticleLevels<dim>::Particle>
  CoarseParticleLevels<dim>::particles_from(
    const std::map<Key, Sums> &sums) const
  {
    constexpr unsigned int n_sym =
      SymmetricTensor<2, dim>::n_independent_components;
    std::map<Key, Sums> total;
    if (Utilities::MPI::n_mpi_processes(communicator) == 1)
      total = sums;
    else
      {
        // Each cell's sums go to the rank that holds most of its mass and
        // are added there in the order of the ranks.
        std::vector<std::pair<Key, double>> claims;
        for (const auto &[k, s] : sums)
          claims.emplace_back(k, s.mass);
        const auto owners = agree_on_owners(claims, communicator);
        std::map<unsigned int, std::pair<std::vector<Key>, std::vector<double>>>
          to_owner;
        for (const auto &[k, s] : sums)
          {
            const auto found =
              std::lower_bound(owners.first.begin(), owners.first.end(), k);
            auto &message =
              to_owner[owners.second[found - owners.first.begin()]];
            message.first.push_back(k);
            message.second.push_back(s.mass);
            message.second.push_back(s.volume);
            for (unsigned int d = 0; d < dim; ++d)
              message.second.push_back(s.first_moment[d]);
            for (unsigned int c = 0; c < n_sym; ++c)
              message.second.push_back(s.volume_stress.access_raw_entry(c));
          }
        for (const auto &[rank, message] :
             Utilities::MPI::some_to_some(communicator, to_owner))
          for (unsigned int j = 0; j < message.first.size(); ++j)
            {
              const double *v = message.second.data() + j * (2 + dim + n_sym);
              Sums         &s = total[message.first[j]];
              s.mass += v[0];
              s.volume += v[1];
              for (unsigned int d = 0; d < dim; ++d)
                s.first_moment[d] += v[2 + d];
              for (unsigned int c = 0; c < n_sym; ++c)
                s.volume_stress.access_raw_entry(c) += v[2 + dim + c];
            }
      }

    // The five rules of Section 7: summed mass and volume, centre-of-mass
    // position, volume-weighted stress.
    std::vector<Particle> particles;
    particles.reserve(total.size());
    for (const auto &[k, s] : total)
      {
        Particle p;
        p.grain  = unpack(k).first;
        p.mass   = s.mass;
        p.volume = s.volume;
        for (unsigned int d = 0; d < dim; ++d)
          p.position[d] = s.first_moment[d] / s.mass;
        for (unsigned int c = 0; c < n_sym; ++c)
          p.stress.access_raw_entry(c) =
            s.volume_stress.access_raw_entry(c) / s.volume;
        particles.push_back(p);
      }
    return particles;
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::discretize(Level &level, const Rows &below) const
  {
    const unsigned int n_particles = level.particles.size();
    const unsigned int this_rank =
      Utilities::MPI::this_mpi_process(communicator);

    // Each particle's cell nodes, shape values and gradients, and this
    // rank's share of the lumped mass (36) of the nodes it weighs on.
    std::vector<std::array<Key, n_nodes>>    particle_nodes(n_particles);
    std::vector<std::array<double, n_nodes>> values(n_particles);
    std::map<Key, double>                    partial_mass;
    level.particle_gradients.resize(n_particles);
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        const Particle &particle = level.particles[p];
        Point<dim>      xi;
        const auto      cell =
          cell_of<dim>(particle.position / level.scale, level.n_cells, xi);
        Tensor<1, dim> dN_dxi[n_nodes];
        Q1Shape<dim>::evaluate(xi, values[p].data(), dN_dxi); // Eq. (14)
        for (unsigned int k = 0; k < n_nodes; ++k)
          {
            std::array<unsigned int, dim> node;
            for (unsigned int d = 0; d < dim; ++d)
              {
                node[d] = cell[d] + ((k >> d) & 1);
                if (periodic[d])
                  node[d] %= level.n_cells[d];
                level.particle_gradients[p][k][d] =
                  dN_dxi[k][d] / level.spacing[d]; // Eq. (20)
              }
            particle_nodes[p][k] = key(particle.grain, node);
            if (values[p][k] > 0)
              partial_mass[particle_nodes[p][k]] +=
                particle.mass * values[p][k];
          }
      }

    // The nodes with mass on any rank in the order of (grain, node), their
    // owners, and their global numbers: by owner, then (grain, node).
    std::vector<Key>          all_nodes;
    std::vector<unsigned int> owner;
    {
      std::vector<std::pair<Key, double>> claims(partial_mass.begin(),
                                                 partial_mass.end());
      std::tie(all_nodes, owner) = agree_on_owners(claims, communicator);
    }
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
    std::vector<unsigned int> first_of_rank(n_ranks + 1, 0);
    for (const unsigned int r : owner)
      ++first_of_rank[r + 1];
    for (unsigned int r = 0; r < n_ranks; ++r)
      first_of_rank[r + 1] += first_of_rank[r];
    std::vector<types::global_dof_index> global_node(all_nodes.size());
    {
      std::vector<unsigned int> next = first_of_rank;
      for (unsigned int j = 0; j < all_nodes.size(); ++j)
        global_node[j] = next[owner[j]]++;
    }
    const auto position_of = [&](const Key k) -> int {
      const auto found =
        std::lower_bound(all_nodes.begin(), all_nodes.end(), k);
      return found == all_nodes.end() || *found != k ?
               -1 :
               int(found - all_nodes.begin());
    };

    // The prolongation's rows: node i of the level below lies at i / 2 of
    // this one, weight 1 at an even i, 1/2 on each side at an odd one.
    std::vector<std::pair<int, double>> row_entries;
    std::vector<unsigned int>           row_start{0};
    for (unsigned int r = 0; r < below.nodes.size(); ++r)
      {
        const auto [grain, fine_node] = unpack(below.nodes[r]);
        std::array<std::array<std::pair<unsigned int, double>, 2>, dim> f;
        std::array<unsigned int, dim>                                   n_f;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const unsigned int i = fine_node[d];
            if (i % 2 == 0)
              {
                f[d][0] = {i / 2, 1.};
                n_f[d]  = 1;
              }
            else
              {
                unsigned int upper = (i + 1) / 2;
                if (periodic[d])
                  upper %= level.n_cells[d];
                f[d][0] = {(i - 1) / 2, 0.5};
                f[d][1] = {upper, 0.5};
                n_f[d]  = 2;
              }
          }
        for (unsigned int k = 0; k < n_nodes; ++k)
          {
            std::array<unsigned int, dim> node;
            double                        weight = 1;
            bool                          exists = true;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int side = (k >> d) & 1;
                if (side >= n_f[d])
                  exists = false;
                else
                  {
                    node[d] = f[d][side].first;
                    weight *= f[d][side].second;
                  }
              }
            const int j = exists ? position_of(key(grain, node)) : -1;
            if (j >= 0)
              row_entries.emplace_back(j, weight);
          }
        row_start.push_back(row_entries.size());
        level.to_finer.on_normal_line.push_back(
          fine_node[below.components[r]] % 2 == 0);
      }

    // Owned unknowns (dim per owned node) and the ghosts that this rank's
    // particles and rows refer to.
    const types::global_dof_index n_global = dim * all_nodes.size();
    IndexSet                      owned(n_global), ghosts(n_global);
    owned.add_range(dim * first_of_rank[this_rank],
                    dim * first_of_rank[this_rank + 1]);
    const auto add_ghost = [&](const int j) {
      if (j >= 0 && owner[j] != this_rank)
        ghosts.add_range(dim * global_node[j], dim * (global_node[j] + 1));
    };
    for (const auto &[j, weight] : row_entries)
      add_ghost(j);
    std::vector<std::array<int, n_nodes>> node_position(n_particles);
    for (unsigned int p = 0; p < n_particles; ++p)
      for (unsigned int k = 0; k < n_nodes; ++k)
        {
          node_position[p][k] = position_of(particle_nodes[p][k]);
          add_ghost(node_position[p][k]);
        }
    ghosts.compress();
    level.partitioner =
      std::make_shared<Utilities::MPI::Partitioner>(owned,
                                                    ghosts,
                                                    communicator);
    level.in.reinit(level.partitioner);
    level.out.reinit(level.partitioner);
    const auto local_unknown = [&](const int j) {
      return int(level.partitioner->global_to_local(dim * global_node[j]));
    };

    // The local nodes, owned in the order of (grain, node), then ghosts;
    // the power iteration starts from a vector of the position of each
    // unknown in the order of (grain, node, component).
    const unsigned int n_owned = level.partitioner->locally_owned_size();
    level.nodes.resize((n_owned + level.partitioner->n_ghost_indices()) / dim);
    level.start.resize(n_owned);
    for (unsigned int j = 0; j < all_nodes.size(); ++j)
      if (owner[j] == this_rank || ghosts.is_element(dim * global_node[j]))
        {
          const unsigned int i = local_unknown(j);
          level.nodes[i / dim] = all_nodes[j];
          for (unsigned int c = 0; c < dim && i < n_owned; ++c)
            {
              const double q     = dim * j + c;
              level.start[i + c] = 1 + 0.5 * std::sin(1.7 * q * q + 0.3 * q);
            }
        }

    // Lumped masses, Eq. (36), and the particles' unknowns.
    LinearAlgebra::distributed::Vector<double> &sum = level.out;
    sum                                             = 0.;
    level.particle_unknowns.resize(n_particles);
    for (unsigned int p = 0; p < n_particles; ++p)
      for (unsigned int k = 0; k < n_nodes; ++k)
        {
          if (node_position[p][k] < 0)
            {
              level.particle_unknowns[p][k] = -1;
              continue;
            }
          const int i                   = local_unknown(node_position[p][k]);
          level.particle_unknowns[p][k] = i;
          for (unsigned int d = 0; d < dim; ++d)
            sum.local_element(i + d) += level.particles[p].mass * values[p][k];
        }
    sum.compress(VectorOperation::add);
    level.mass.assign(sum.begin(), sum.begin() + n_owned);

    // The diagonal of M^l, Eq. (118): with y = e_a at node k, grad y = e_a
    // (x) g and
    // (T : grad^s y + sigma tr grad y) g has the a-th component
    // (lambda + mu) g_a^2 + mu |g|^2 + g_a (sigma g)_a.
    sum = 0.;
    for (unsigned int i = 0; i < n_owned; ++i)
      sum.local_element(i) = level.mass[i];
    const double c = theta_dt * theta_dt;
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        const Particle   &particle = level.particles[p];
        const Elasticity &T        = elasticity[particle.grain];
        for (unsigned int k = 0; k < n_nodes; ++k)
          if (level.particle_unknowns[p][k] >= 0)
            {
              const Tensor<1, dim> &g       = level.particle_gradients[p][k];
              const Tensor<1, dim>  sigma_g = particle.stress * g;
              for (unsigned int a = 0; a < dim; ++a)
                sum.local_element(level.particle_unknowns[p][k] + a) +=
                  c * particle.volume *
                  ((T.lambda + T.mu) * g[a] * g[a] + T.mu * (g * g) +
                   g[a] * sigma_g[a]);
            }
      }
    sum.compress(VectorOperation::add);
    level.diagonal.assign(sum.begin(), sum.begin() + n_owned);
    for (unsigned int i = 0; i < n_owned; ++i)
      if (!(level.diagonal[i] > 0) || !std::isfinite(level.diagonal[i]))
        level.diagonal[i] = level.mass[i];

    // The prolongation in local unknowns, and the factors of the mass-
    // weighted restriction from the masses below.
    Weights &w  = level.to_finer;
    w.row_start = row_start;
    sum         = 0.;
    for (unsigned int r = 0; r < below.nodes.size(); ++r)
      for (unsigned int k = row_start[r]; k < row_start[r + 1]; ++k)
        {
          const unsigned int column =
            local_unknown(row_entries[k].first) + below.components[r];
          w.column.push_back(column);
          w.weight.push_back(row_entries[k].second);
          sum.local_element(column) += row_entries[k].second * below.mass[r];
        }
    sum.compress(VectorOperation::add);
    level.restriction_scale.resize(n_owned);
    for (unsigned int i = 0; i < n_owned; ++i)
      level.restriction_scale[i] =
        sum.local_element(i) > 0 ? level.mass[i] / sum.local_element(i) : 0.;
  }


  template <int dim>
  double
  CoarseParticleLevels<dim>::estimate_max_eigenvalue(const unsigned int l) const
  {
    const Level &level = levels[l - 1];
    if (level.partitioner->size() == 0)
      return 1;
    std::vector<double> v      = level.start, Mv;
    double              lambda = 1;
    for (unsigned int k = 0; k < 30; ++k)
      {
        vmult(l, v, Mv);
        std::vector<double> norms(2, 0.);
        for (unsigned int i = 0; i < v.size(); ++i)
          {
            Mv[i] /= level.diagonal[i];
            norms[0] += v[i] * v[i];
            norms[1] += Mv[i] * Mv[i];
          }
        Utilities::MPI::sum(norms, communicator, norms);
        lambda = std::sqrt(norms[1] / norms[0]);
        for (unsigned int i = 0; i < v.size(); ++i)
          v[i] = Mv[i] / std::sqrt(norms[1]);
      }
    return lambda;
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::hold(const std::vector<bool> &fixed)
  {
    const std::vector<bool> *below = &fixed;
    for (Level &level : levels)
      {
        const Weights &w    = level.to_finer;
        auto          &held = level.out;
        held                = 0.;
        for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
          if ((*below)[r] && w.on_normal_line[r])
            for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
              held.local_element(w.column[k]) = 1;
        held.compress(VectorOperation::max);
        held.update_ghost_values();
        level.held.resize(level.nodes.size() * dim);
        for (unsigned int i = 0; i < level.held.size(); ++i)
          level.held[i] = held.local_element(i) > 0;
        held.zero_out_ghost_values();
        // The owned unknowns come first: they are the rows of the next
        // level's prolongation.
        below = &level.held;
      }
  }


  template <int dim>
  bool
  CoarseParticleLevels<dim>::is_held(const unsigned int l,
                                     const unsigned int i) const
  {
    const Level &level = levels[l - 1];
    return !level.held.empty() && level.held[i];
  }


  template <int dim>
  unsigned int
  CoarseParticleLevels<dim>::n_levels() const
  {
    return levels.size();
  }


  template <int dim>
  unsigned int
  CoarseParticleLevels<dim>::n_unknowns(const unsigned int level) const
  {
    return levels[level - 1].mass.size();
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::vmult(const unsigned int         l,
                                   const std::vector<double> &y,
                                   std::vector<double>       &My) const
  {
    const Level &level = levels[l - 1];
    auto        &Y     = level.in;
    auto        &sum   = level.out;
    std::copy(y.begin(), y.end(), Y.begin());
    Y.update_ghost_values();
    sum = 0.;
    for (unsigned int i = 0; i < y.size(); ++i)
      sum.local_element(i) = level.mass[i] * y[i];
    const auto   held = [&](const unsigned int i) { return is_held(l, i); };
    const double c    = theta_dt * theta_dt;
    for (unsigned int p = 0; p < level.particles.size(); ++p)
      {
        const auto    &unknowns  = level.particle_unknowns[p];
        const auto    &gradients = level.particle_gradients[p];
        Tensor<2, dim> grad_y;
        for (unsigned int k = 0; k < n_nodes; ++k)
          if (unknowns[k] >= 0)
            for (unsigned int a = 0; a < dim; ++a)
              if (!held(unknowns[k] + a))
                grad_y[a] += Y.local_element(unknowns[k] + a) * gradients[k];
        // Eq. (118) by the derivative of the trial stress (40) and
        // volume (39) at n + theta: T : grad^s y + sigma tr grad y.
        const Elasticity             &T  = elasticity[level.particles[p].grain];
        const double                  tr = trace(grad_y);
        const SymmetricTensor<2, dim> stress =
          T.lambda * tr * unit_symmetric_tensor<dim>() +
          2 * T.mu * symmetrize(grad_y) + tr * level.particles[p].stress;
        const double V = c * level.particles[p].volume;
        for (unsigned int k = 0; k < n_nodes; ++k)
          if (unknowns[k] >= 0)
            {
              const Tensor<1, dim> f = V * (stress * gradients[k]);
              for (unsigned int a = 0; a < dim; ++a)
                sum.local_element(unknowns[k] + a) += f[a];
            }
      }
    sum.compress(VectorOperation::add);
    // A held unknown's row is its diagonal alone.
    My.resize(y.size());
    for (unsigned int i = 0; i < y.size(); ++i)
      My[i] = held(i) ? level.diagonal[i] * y[i] : sum.local_element(i);
  }


  template <int dim>
  const std::vector<double> &
  CoarseParticleLevels<dim>::diagonal(const unsigned int level) const
  {
    return levels[level - 1].diagonal;
  }


  template <int dim>
  double
  CoarseParticleLevels<dim>::max_eigenvalue(const unsigned int level) const
  {
    return levels[level - 1].max_eigenvalue;
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::restrict_defect(const unsigned int         l,
                                             const std::vector<double> &fine,
                                             std::vector<double> &coarse) const
  {
    const Level   &level = levels[l - 1];
    const Weights &w     = level.to_finer;
    auto          &sum   = level.out;
    sum                  = 0.;
    for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
      for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
        sum.local_element(w.column[k]) += w.weight[k] * fine[r];
    sum.compress(VectorOperation::add);
    // Mass weighted (Section 7.2): s_I = m_I sum_i w_Ii E_i / sum_i w_Ii m_i.
    coarse.resize(level.mass.size());
    for (unsigned int i = 0; i < coarse.size(); ++i)
      coarse[i] =
        is_held(l, i) ? 0. : sum.local_element(i) * level.restriction_scale[i];
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::prolongate(const unsigned int         l,
                                        const std::vector<double> &coarse,
                                        std::vector<double>       &fine) const
  {
    const Level   &level = levels[l - 1];
    const Weights &w     = level.to_finer;
    auto          &C     = level.in;
    std::copy(coarse.begin(), coarse.end(), C.begin());
    C.update_ghost_values();
    for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
      for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
        fine[r] += w.weight[k] * C.local_element(w.column[k]);
  }


  template <int dim>
  typename CoarseParticleLevels<dim>::Summary
  CoarseParticleLevels<dim>::summary(const unsigned int l) const
  {
    const Level &level = levels[l - 1];
    Summary      s;
    s.n_particles =
      Utilities::MPI::sum<unsigned int>(level.particles.size(), communicator);
    s.n_unknowns = level.partitioner->size();
    s.n_cells    = level.n_cells;
    s.max_particles_per_rank =
      Utilities::MPI::max<unsigned int>(level.particles.size(), communicator);
    s.max_unknowns_per_rank =
      Utilities::MPI::max<unsigned int>(level.mass.size(), communicator);
    for (const Particle &p : level.particles)
      {
        s.mass += p.mass;
        s.volume += p.volume;
        s.first_moment += p.mass * p.position;
      }
    for (unsigned int i = 0; i < level.mass.size(); i += dim)
      s.nodal_mass += level.mass[i];
    s.mass         = Utilities::MPI::sum(s.mass, communicator);
    s.volume       = Utilities::MPI::sum(s.volume, communicator);
    s.first_moment = Utilities::MPI::sum(s.first_moment, communicator);
    s.nodal_mass   = Utilities::MPI::sum(s.nodal_mass, communicator);
    return s;
  }


  template <int dim>
  std::pair<Point<dim>, unsigned int>
  CoarseParticleLevels<dim>::location(const unsigned int l,
                                      const unsigned int i) const
  {
    const Level &level = levels[l - 1];
    const auto   node  = unpack(level.nodes[i / dim]).second;
    Point<dim>   x;
    for (unsigned int d = 0; d < dim; ++d)
      x[d] = node[d] * level.scale;
    return {x, i % dim};
  }


  template class CoarseParticleLevels<2>;
  template class CoarseParticleLevels<3>;
} // namespace gmpm
