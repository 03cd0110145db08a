#include <gmpm/multilevel/coarse_particle_levels.h>
#include <gmpm/transfer/q1_shape.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <map>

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
     * The five rules of Section 7 for the particles of one cell and grain:
     * summed mass and volume, centre-of-mass position, volume-weighted
     * stress.
     */
    template <int dim>
    struct Accumulator
    {
      double                  mass   = 0;
      double                  volume = 0;
      Tensor<1, dim>          first_moment;
      SymmetricTensor<2, dim> volume_stress;

      void
      add(const Point<dim>              &x,
          const double                   m,
          const double                   V,
          const SymmetricTensor<2, dim> &sigma)
      {
        mass += m;
        volume += V;
        first_moment += m * x;
        volume_stress += V * sigma;
      }
    };
  } // namespace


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
    : elasticity(grain_elasticity)
    , theta_dt(theta_dt)
    , communicator(communicator)
  {
    constexpr unsigned int n_sym =
      SymmetricTensor<2, dim>::n_independent_components;
    std::array<unsigned int, dim> n_cells;
    Tensor<1, dim>                spacing;
    for (unsigned int d = 0; d < dim; ++d)
      {
        periodic[d] = lattice.periodic[d];
        n_cells[d]  = lattice.n_cells[d];
        spacing[d]  = lattice.spacing[d];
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
    // from this rank's points, gathered on every rank in the order of
    // (grain, cell).
    using Key = std::pair<unsigned int, std::array<unsigned int, dim>>;
    std::map<Key, Accumulator<dim>> cells;
    for (const FinePoint &p : points)
      {
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = p.cell[d] + p.xi[d];
        cells[{p.grain, p.cell}].add(x, p.mass, p.volume, p.stress);
      }
    const unsigned int  row = 1 + 2 * dim + 2 + n_sym;
    std::vector<double> local;
    local.reserve(row * cells.size());
    for (const auto &[key, a] : cells)
      {
        local.push_back(key.first);
        for (unsigned int d = 0; d < dim; ++d)
          local.push_back(key.second[d]);
        for (unsigned int d = 0; d < dim; ++d)
          local.push_back(a.first_moment[d] / a.mass);
        local.push_back(a.mass);
        local.push_back(a.volume);
        for (unsigned int k = 0; k < n_sym; ++k)
          local.push_back(a.volume_stress.access_raw_entry(k) / a.volume);
      }
    std::vector<std::pair<Key, Particle>> gathered;
    for (const auto &received : Utilities::MPI::all_gather(communicator, local))
      for (unsigned int k = 0; k + row <= received.size(); k += row)
        {
          const double *r = received.data() + k;
          Key           key;
          Particle      p;
          key.first = p.grain = static_cast<unsigned int>(r[0]);
          for (unsigned int d = 0; d < dim; ++d)
            {
              key.second[d] = static_cast<unsigned int>(r[1 + d]);
              p.position[d] = r[1 + dim + d];
            }
          p.mass   = r[1 + 2 * dim];
          p.volume = r[2 + 2 * dim];
          for (unsigned int s = 0; s < n_sym; ++s)
            p.stress.access_raw_entry(s) = r[3 + 2 * dim + s];
          gathered.emplace_back(key, p);
        }
    std::stable_sort(gathered.begin(),
                     gathered.end(),
                     [](const auto &a, const auto &b) {
                       return a.first < b.first;
                     });

    std::vector<Particle> particles;
    for (const auto &entry : gathered)
      particles.push_back(entry.second);
    double scale = 1;
    while (true)
      {
        n_cells = coarsened(n_cells);
        scale *= 2;
        Level level;
        level.n_cells   = n_cells;
        level.scale     = scale;
        level.spacing   = scale * spacing;
        level.particles = std::move(particles);
        discretize(level);
        levels.push_back(std::move(level));
        if (levels.size() + 1 >= n_levels || !coarsens(n_cells))
          break;
        // The next level's particles: one per cell of this level and grain.
        std::map<Key, Accumulator<dim>> next;
        for (const Particle &p : levels.back().particles)
          {
            Point<dim> xi;
            const auto cell = cell_of<dim>(p.position / scale, n_cells, xi);
            next[{p.grain, cell}].add(p.position, p.mass, p.volume, p.stress);
          }
        particles.clear();
        for (const auto &[key, a] : next)
          particles.push_back({key.first,
                               Point<dim>(a.first_moment / a.mass),
                               a.mass,
                               a.volume,
                               a.volume_stress / a.volume});
      }

    // lambda_max(D^-1 M^l) by power iteration, the same on every rank.
    for (unsigned int l = 1; l <= levels.size(); ++l)
      {
        Level              &level = levels[l - 1];
        std::vector<double> v(level.mass.size()), Mv;
        for (unsigned int i = 0; i < v.size(); ++i)
          v[i] = 1 + 0.5 * std::sin(1.7 * i * i + 0.3 * i);
        for (unsigned int k = 0; k < 30 && !v.empty(); ++k)
          {
            vmult(l, v, Mv);
            double norm_v = 0, norm_Mv = 0;
            for (unsigned int i = 0; i < v.size(); ++i)
              {
                Mv[i] /= level.diagonal[i];
                norm_v += v[i] * v[i];
                norm_Mv += Mv[i] * Mv[i];
              }
            level.max_eigenvalue = std::sqrt(norm_Mv / norm_v);
            for (unsigned int i = 0; i < v.size(); ++i)
              v[i] = Mv[i] / std::sqrt(norm_Mv);
          }
      }

    // Prolongation weights and restriction factors, finest coarse level
    // first: its rows are this rank's unknowns of the system.
    for (unsigned int l = 0; l < levels.size(); ++l)
      {
        std::vector<unsigned int>                  grains, components;
        std::vector<std::array<unsigned int, dim>> nodes;
        std::vector<double>                        mass_below;
        if (l == 0)
          {
            for (const auto &u : fine_unknowns)
              {
                grains.push_back(u.block);
                std::array<unsigned int, dim> node;
                std::copy(u.node.begin(), u.node.begin() + dim, node.begin());
                nodes.push_back(node);
                components.push_back(u.component);
              }
            mass_below = fine_mass;
          }
        else
          {
            const Level &below = levels[l - 1];
            for (unsigned int i = 0; i < below.mass.size(); ++i)
              {
                grains.push_back(below.nodes[i / dim].first);
                nodes.push_back(below.nodes[i / dim].second);
                components.push_back(i % dim);
              }
            mass_below = below.mass;
          }
        Level &level   = levels[l];
        level.to_finer = weights_to(level, grains, nodes, components);
        std::vector<double> restricted_mass(level.mass.size(), 0.);
        const Weights      &w = level.to_finer;
        for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
          for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
            restricted_mass[w.column[k]] += w.weight[k] * mass_below[r];
        if (l == 0)
          Utilities::MPI::sum(restricted_mass, communicator, restricted_mass);
        level.restriction_scale.resize(level.mass.size());
        for (unsigned int i = 0; i < level.mass.size(); ++i)
          level.restriction_scale[i] =
            restricted_mass[i] > 0 ? level.mass[i] / restricted_mass[i] : 0.;
      }
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::discretize(Level &level) const
  {
    // The nodes with mass, numbered in the order of (grain, node).
    using Node = std::pair<unsigned int, std::array<unsigned int, dim>>;
    const unsigned int                     n_particles = level.particles.size();
    std::vector<std::array<Node, n_nodes>> particle_nodes(n_particles);
    std::vector<std::array<double, n_nodes>> values(n_particles);
    std::map<Node, unsigned int>             node_number;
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
            Node &node = particle_nodes[p][k];
            node.first = particle.grain;
            for (unsigned int d = 0; d < dim; ++d)
              {
                node.second[d] = cell[d] + ((k >> d) & 1);
                if (periodic[d])
                  node.second[d] %= level.n_cells[d];
                level.particle_gradients[p][k][d] =
                  dN_dxi[k][d] / level.spacing[d]; // Eq. (20)
              }
            if (values[p][k] > 0)
              node_number.emplace(node, 0);
          }
      }
    unsigned int n = 0;
    for (auto &[node, number] : node_number)
      {
        number = n++;
        level.nodes.push_back(node);
      }

    // Lumped masses, Eq. (36), and the particles' unknowns.
    level.mass.assign(dim * n, 0.);
    level.particle_unknowns.resize(n_particles);
    for (unsigned int p = 0; p < n_particles; ++p)
      {
        for (unsigned int k = 0; k < n_nodes; ++k)
          {
            const auto found = node_number.find(particle_nodes[p][k]);
            if (found == node_number.end())
              {
                level.particle_unknowns[p][k] = -1;
                continue;
              }
            const unsigned int i          = dim * found->second;
            level.particle_unknowns[p][k] = int(i);
            for (unsigned int d = 0; d < dim; ++d)
              level.mass[i + d] += level.particles[p].mass * values[p][k];
          }
      }

    // The diagonal of M^l, Eq. (118): with y = e_a at node k, grad y = e_a
    // (x) g and
    // (T : grad^s y + sigma tr grad y) g has the a-th component
    // (lambda + mu) g_a^2 + mu |g|^2 + g_a (sigma g)_a.
    level.diagonal = level.mass;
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
                level.diagonal[level.particle_unknowns[p][k] + a] +=
                  c * particle.volume *
                  ((T.lambda + T.mu) * g[a] * g[a] + T.mu * (g * g) +
                   g[a] * sigma_g[a]);
            }
      }
    for (unsigned int i = 0; i < level.diagonal.size(); ++i)
      if (!(level.diagonal[i] > 0) || !std::isfinite(level.diagonal[i]))
        level.diagonal[i] = level.mass[i];
  }


  template <int dim>
  typename CoarseParticleLevels<dim>::Weights
  CoarseParticleLevels<dim>::weights_to(
    const Level                                      &coarse,
    const std::vector<unsigned int>                  &grains,
    const std::vector<std::array<unsigned int, dim>> &nodes,
    const std::vector<unsigned int>                  &components) const
  {
    Weights w;
    w.row_start.push_back(0);
    for (unsigned int r = 0; r < grains.size(); ++r)
      {
        // Node i of the level below lies at i / 2 of the coarse one:
        // weight 1 at an even i, 1/2 on each side at an odd one.
        std::array<std::array<std::pair<unsigned int, double>, 2>, dim> f;
        std::array<unsigned int, dim>                                   n_f;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const unsigned int i = nodes[r][d];
            if (i % 2 == 0)
              {
                f[d][0] = {i / 2, 1.};
                n_f[d]  = 1;
              }
            else
              {
                unsigned int upper = (i + 1) / 2;
                if (periodic[d])
                  upper %= coarse.n_cells[d];
                f[d][0] = {(i - 1) / 2, 0.5};
                f[d][1] = {upper, 0.5};
                n_f[d]  = 2;
              }
          }
        for (unsigned int k = 0; k < n_nodes; ++k)
          {
            std::pair<unsigned int, std::array<unsigned int, dim>> node;
            node.first    = grains[r];
            double weight = 1;
            bool   exists = true;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int side = (k >> d) & 1;
                if (side >= n_f[d])
                  exists = false;
                else
                  {
                    node.second[d] = f[d][side].first;
                    weight *= f[d][side].second;
                  }
              }
            if (!exists)
              continue;
            const auto found =
              std::lower_bound(coarse.nodes.begin(), coarse.nodes.end(), node);
            if (found == coarse.nodes.end() || *found != node)
              continue;
            w.column.push_back(dim * (found - coarse.nodes.begin()) +
                               components[r]);
            w.weight.push_back(weight);
          }
        w.row_start.push_back(w.column.size());
        w.on_normal_line.push_back(nodes[r][components[r]] % 2 == 0);
      }
    return w;
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::hold(const std::vector<bool> &fixed)
  {
    const std::vector<bool> *below = &fixed;
    for (unsigned int l = 0; l < levels.size(); ++l)
      {
        Level           &level = levels[l];
        const Weights   &w     = level.to_finer;
        std::vector<int> held(level.mass.size(), 0);
        for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
          if ((*below)[r] && w.on_normal_line[r])
            for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
              held[w.column[k]] = 1;
        if (l == 0)
          Utilities::MPI::max(held, communicator, held);
        level.held.assign(held.begin(), held.end());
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
    My.resize(y.size());
    for (unsigned int i = 0; i < y.size(); ++i)
      My[i] = level.mass[i] * y[i];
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
                grad_y[a] += y[unknowns[k] + a] * gradients[k];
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
                My[unknowns[k] + a] += f[a];
            }
      }
    // A held unknown's row is its diagonal alone.
    for (unsigned int i = 0; i < y.size(); ++i)
      if (held(i))
        My[i] = level.diagonal[i] * y[i];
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
    coarse.assign(level.mass.size(), 0.);
    for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
      for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
        coarse[w.column[k]] += w.weight[k] * fine[r];
    if (l == 1)
      Utilities::MPI::sum(coarse, communicator, coarse);
    // Mass weighted (Section 7.2): s_I = m_I sum_i w_Ii E_i / sum_i w_Ii m_i.
    for (unsigned int i = 0; i < coarse.size(); ++i)
      coarse[i] *= is_held(l, i) ? 0. : level.restriction_scale[i];
  }


  template <int dim>
  void
  CoarseParticleLevels<dim>::prolongate(const unsigned int         l,
                                        const std::vector<double> &coarse,
                                        std::vector<double>       &fine) const
  {
    const Weights &w = levels[l - 1].to_finer;
    for (unsigned int r = 0; r + 1 < w.row_start.size(); ++r)
      for (unsigned int k = w.row_start[r]; k < w.row_start[r + 1]; ++k)
        fine[r] += w.weight[k] * coarse[w.column[k]];
  }


  template <int dim>
  typename CoarseParticleLevels<dim>::Summary
  CoarseParticleLevels<dim>::summary(const unsigned int l) const
  {
    const Level &level = levels[l - 1];
    Summary      s;
    s.n_particles = level.particles.size();
    s.n_unknowns  = level.mass.size();
    s.n_cells     = level.n_cells;
    for (const Particle &p : level.particles)
      {
        s.mass += p.mass;
        s.volume += p.volume;
        s.first_moment += p.mass * p.position;
      }
    for (unsigned int i = 0; i < level.mass.size(); i += dim)
      s.nodal_mass += level.mass[i];
    return s;
  }


  template <int dim>
  std::pair<Point<dim>, unsigned int>
  CoarseParticleLevels<dim>::location(const unsigned int l,
                                      const unsigned int i) const
  {
    const Level &level = levels[l - 1];
    Point<dim>   x;
    for (unsigned int d = 0; d < dim; ++d)
      x[d] = level.nodes[i / dim].second[d] * level.scale;
    return {x, i % dim};
  }


  template class CoarseParticleLevels<2>;
  template class CoarseParticleLevels<3>;
} // namespace gmpm
