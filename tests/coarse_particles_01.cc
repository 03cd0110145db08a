// The coarse levels of the paper's multilevel preconditioner (Section 7.2,
// CoarseParticleLevels) for two grains on a 32 x 32 grid (a disk and a
// box, 2 x 2 points per cell, masses, volumes and stresses varying from
// point to point), five coarse levels down to 1 x 1 cell:
//
// - the coarse particles conserve mass, volume and the first moment of
//   mass (rules 1-4 of Section 7: the centre of mass of every cell is
//   kept) on every level, and the coarse nodal masses sum to the mass, to
//   1e-14;
// - a level has one particle per occupied cell of the level below;
// - the prolongation reproduces a bilinear field exactly (1e-14) at every
//   unknown of the level below whose coarse nodes all exist, and those are
//   all but the counted few;
// - diagonal() is e_i . M^l e_i of vmult() to round-off, and M^l is
//   symmetric when the stress is zero;
// - on 2 ranks (each holding half the points and unknowns) every level is
//   the same as on one, and the levels are distributed: on level 1 no
//   rank holds more than 60 % of the particles or owns more than 60 % of
//   the unknowns (printed: the largest shares).
//@ label debug

#include <gmpm/multilevel/coarse_particle_levels.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "tests.h"

using namespace gmpm;
constexpr int dim          = 2;
using Levels               = CoarseParticleLevels<dim>;
using Location             = solvers::NonlinearSystem::Location;
constexpr unsigned n_cells = 32;


double
bilinear(const Point<dim> &x, const unsigned int component)
{
  return 0.3 + component + 0.7 * x[0] - 0.2 * x[1] + 0.05 * x[0] * x[1];
}


int
main(int argc, char **argv)
{
  MPILogInit         log(argc, argv);
  const unsigned int rank    = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);

  // Points: 2 x 2 per cell of grain 0 (a disk of radius 9 cells about
  // (12.3, 13.1)) and grain 1 (the box [22, 29] x [4, 27]); rank r takes
  // the cells of rows j with j % n_ranks == r.
  std::vector<Levels::FinePoint> points;
  double                         mass = 0, volume = 0;
  Tensor<1, dim>                 first_moment;
  std::map<std::pair<unsigned int, std::array<unsigned int, dim>>, double>
                                                                   fine_mass;
  std::set<std::pair<unsigned int, std::array<unsigned int, dim>>> occupied;
  for (unsigned int i = 0; i < n_cells; ++i)
    for (unsigned int j = 0; j < n_cells; ++j)
      for (unsigned int q = 0; q < 4; ++q)
        {
          const Point<dim> xi(0.25 + 0.5 * (q % 2), 0.25 + 0.5 * (q / 2));
          const Point<dim> x(i + xi[0], j + xi[1]);
          const bool       in_disk = (x - Point<dim>(12.3, 13.1)).norm() < 9;
          const bool in_box = x[0] > 22 && x[0] < 29 && x[1] > 4 && x[1] < 27;
          if (!in_disk && !in_box)
            continue;
          Levels::FinePoint p;
          p.grain        = in_disk ? 0 : 1;
          p.cell         = {{i, j}};
          p.xi           = xi;
          p.mass         = 1 + 0.1 * std::sin(x[0] + 2 * x[1]);
          p.volume       = 0.25 * (1 + 0.05 * std::cos(3 * x[0] - x[1]));
          p.stress[0][0] = -1e6 * (1 + 0.1 * x[1]);
          p.stress[1][1] = -2e6;
          p.stress[0][1] = 3e5 * std::sin(x[0]);
          mass += p.mass;
          volume += p.volume;
          first_moment += p.mass * x;
          // The fine lumped mass (36) at the cell's nodes.
          for (unsigned int k = 0; k < 4; ++k)
            {
              const unsigned int a = k % 2, b = k / 2;
              fine_mass[{p.grain, {{i + a, j + b}}}] +=
                p.mass * (a ? xi[0] : 1 - xi[0]) * (b ? xi[1] : 1 - xi[1]);
            }
          occupied.insert({p.grain, p.cell});
          if (j % n_ranks == rank)
            points.push_back(p);
        }
  const unsigned int occupied_cells = occupied.size();
  // Fine unknowns: every node with mass, component by component; rank r
  // takes the nodes of rows with index % n_ranks == r.
  std::vector<Location> unknowns;
  std::vector<double>   unknown_mass;
  for (const auto &[node, m] : fine_mass)
    if (node.second[1] % n_ranks == rank)
      for (unsigned int c = 0; c < dim; ++c)
        {
          unknowns.push_back(
            {node.first, {{node.second[0], node.second[1], 0}}, c});
          unknown_mass.push_back(m);
        }

  solvers::NonlinearSystem::Lattice lattice;
  lattice.dim                                      = dim;
  lattice.n_cells                                  = {{n_cells, n_cells, 0}};
  lattice.spacing                                  = {{1e-6, 1e-6, 0}};
  const std::vector<Levels::Elasticity> elasticity = {{5e9, 3e9}, {50e9, 30e9}};
  const double                          theta_dt   = 2e-10;
  const auto build = [&](const std::vector<Levels::FinePoint> &with) {
    return Levels(with,
                  elasticity,
                  lattice,
                  unknowns,
                  unknown_mass,
                  theta_dt,
                  10,
                  MPI_COMM_WORLD);
  };
  Levels                         levels            = build(points);
  std::vector<Levels::FinePoint> unstressed_points = points;
  for (auto &p : unstressed_points)
    p.stress = 0;
  const Levels unstressed = build(unstressed_points);

  deallog << "coarse levels: " << levels.n_levels() << std::endl;

  // A wall at fine node row 4 holding the y components there: held coarse
  // unknowns are y components on that line (node row 2 on level 1, row 1
  // on level 2, none further down), restriction gives them nothing and
  // their rows of M^l are the diagonal alone. Printed: how many of the y
  // components on the line are held (those near a held fine unknown).
  std::vector<bool> fixed(unknowns.size());
  for (unsigned int i = 0; i < unknowns.size(); ++i)
    fixed[i] = unknowns[i].node[1] == 4 && unknowns[i].component == 1;
  levels.hold(fixed);
  // The held unit vectors at once: held columns take no part in M^l, so
  // M^l e is D e on the held rows and zero elsewhere.
  {
    std::vector<double> restricted = unknown_mass;
    for (unsigned int l = 1; l <= levels.n_levels(); ++l)
      {
        std::vector<double> coarse, e(levels.n_unknowns(l), 0.), Me;
        levels.restrict_defect(l, restricted, coarse);
        unsigned int held = 0, on_line = 0, wrong = 0;
        for (unsigned int i = 0; i < coarse.size(); ++i)
          {
            const auto at      = levels.location(l, i);
            const bool at_wall = at.first[1] == 4 && at.second == 1;
            on_line += at_wall ? 1 : 0;
            if (!levels.is_held(l, i))
              continue;
            ++held;
            e[i] = 1;
            wrong += !at_wall || coarse[i] != 0 ? 1 : 0;
          }
        levels.vmult(l, e, Me);
        for (unsigned int k = 0; k < Me.size(); ++k)
          wrong += Me[k] != levels.diagonal(l)[k] * e[k] ? 1 : 0;
        held    = Utilities::MPI::sum(held, MPI_COMM_WORLD);
        on_line = Utilities::MPI::sum(on_line, MPI_COMM_WORLD);
        wrong   = Utilities::MPI::sum(wrong, MPI_COMM_WORLD);
        deallog << "level " << l << ": " << held << " of " << on_line
                << " y components on the wall line held; held ones on the "
                   "line, restricted to zero, rows diagonal: "
                << check(wrong == 0 && (l > 2 || held > 0)) << std::endl;
        restricted = coarse;
      }
  }
  levels.hold(std::vector<bool>(unknowns.size(), false));
  // Level 1 has a particle per occupied cell of the grid and grain; each
  // coarser level has fewer, at least one per grain.
  unsigned int        particles_below = occupied_cells;
  std::vector<double> restricted_below;

  for (unsigned int l = 1; l <= levels.n_levels(); ++l)
    {
      const Levels::Summary s = levels.summary(l);
      deallog << "level " << l << ": " << s.n_cells[0] << " x " << s.n_cells[1]
              << " cells, " << s.n_particles << " particles, " << s.n_unknowns
              << " unknowns" << std::endl;
      if (l == 1)
        {
          const double particle_share =
            double(s.max_particles_per_rank) / s.n_particles;
          const double unknown_share =
            double(s.max_unknowns_per_rank) / s.n_unknowns;
          deallog << "  largest share of one rank: particles " << std::fixed
                  << std::setprecision(2) << particle_share << ", unknowns "
                  << unknown_share << std::defaultfloat << std::setprecision(6)
                  << "; divided among the ranks: "
                  << check(n_ranks == 1 ||
                           (particle_share < 0.6 && unknown_share < 0.6))
                  << std::endl;
        }
      deallog << "  particles: "
              << (l == 1 ? "one per occupied cell and grain: " :
                           "fewer than below, at least one per grain: ")
              << check(l == 1 ?
                         s.n_particles == particles_below :
                         s.n_particles < particles_below && s.n_particles >= 2)
              << std::endl;
      deallog << "  mass, volume, first moment and nodal mass kept to 1e-14: "
              << check(std::abs(s.mass - mass) < 1e-14 * mass &&
                       std::abs(s.volume - volume) < 1e-14 * volume &&
                       (s.first_moment - first_moment).norm() <
                         1e-14 * first_moment.norm() &&
                       std::abs(s.nodal_mass - mass) < 1e-14 * mass)
              << std::endl;

      // Prolongation of a bilinear field to the level below.
      const unsigned int  n = levels.n_unknowns(l);
      std::vector<double> u(n), one(n, 1.);
      for (unsigned int i = 0; i < n; ++i)
        {
          const auto at = levels.location(l, i);
          u[i]          = bilinear(at.first, at.second);
        }
      const unsigned int n_below =
        l == 1 ? unknowns.size() : levels.n_unknowns(l - 1);
      std::vector<double> Pu(n_below, 0.), P1(n_below, 0.);
      levels.prolongate(l, u, Pu);
      levels.prolongate(l, one, P1);
      double       error      = 0;
      unsigned int incomplete = 0;
      for (unsigned int i = 0; i < n_below; ++i)
        {
          Point<dim>   x;
          unsigned int component;
          if (l == 1)
            {
              x         = Point<dim>(unknowns[i].node[0], unknowns[i].node[1]);
              component = unknowns[i].component;
            }
          else
            std::tie(x, component) = levels.location(l - 1, i);
          if (std::abs(P1[i] - 1) > 1e-14)
            ++incomplete;
          else
            error = std::max(error, std::abs(Pu[i] - bilinear(x, component)));
        }
      error      = Utilities::MPI::max(error, MPI_COMM_WORLD);
      incomplete = Utilities::MPI::sum(incomplete, MPI_COMM_WORLD);
      const unsigned int total_below =
        Utilities::MPI::sum(n_below, MPI_COMM_WORLD);
      deallog << "  prolongation exact for a bilinear field (1e-14): "
              << check(error < 1e-14 * 30) << "; rows without every coarse "
              << "node: " << incomplete << " of " << total_below << std::endl;

      // The restriction is mass weighted: the lumped masses of the level
      // below restrict to this level's, which sum to dim times the mass.
      // (Below level 1, the restricted masses are that level's masses.)
      const std::vector<double> &mass_below =
        l == 1 ? unknown_mass : restricted_below;
      std::vector<double> restricted;
      levels.restrict_defect(l, mass_below, restricted);
      double restricted_sum = 0;
      for (const double r : restricted)
        restricted_sum += r;
      restricted_sum = Utilities::MPI::sum(restricted_sum, MPI_COMM_WORLD);
      deallog << "  restricted lumped masses sum to dim x mass (1e-14): "
              << check(std::abs(restricted_sum - dim * mass) < 1e-14 * mass)
              << std::endl;
      restricted_below = restricted;

      // diagonal() against vmult() of unit vectors at every 7th unknown in
      // the global numbering (rank by rank); symmetry of M^l at zero
      // stress is checked on a copy built without stress below.
      const std::vector<unsigned int> counts =
        Utilities::MPI::all_gather(MPI_COMM_WORLD, n);
      const unsigned int first =
        std::accumulate(counts.begin(), counts.begin() + rank, 0u);
      double              diagonal_error = 0;
      std::vector<double> e(n, 0.), Me;
      for (unsigned int g = 0; g < s.n_unknowns; g += 7)
        {
          const bool mine = g >= first && g < first + n;
          if (mine)
            e[g - first] = 1;
          levels.vmult(l, e, Me);
          if (mine)
            {
              const unsigned int i = g - first;
              diagonal_error =
                std::max(diagonal_error,
                         std::abs(Me[i] - levels.diagonal(l)[i]) /
                           levels.diagonal(l)[i]);
              e[i] = 0;
            }
        }
      diagonal_error = Utilities::MPI::max(diagonal_error, MPI_COMM_WORLD);
      deallog << "  diagonal() = e_i . M e_i to 1e-13: "
              << check(diagonal_error < 1e-13) << std::endl;
      particles_below = s.n_particles;

      // Symmetry of M^l without stress: x . M y = y . M x.
      std::vector<double> x(n), y(n), Mx, My;
      for (unsigned int i = 0; i < n; ++i)
        {
          x[i] = std::sin(1.3 * (first + i));
          y[i] = std::cos(0.7 * (first + i) + 0.2);
        }
      unstressed.vmult(l, x, Mx);
      unstressed.vmult(l, y, My);
      std::vector<double> sums(3, 0.);
      for (unsigned int i = 0; i < n; ++i)
        {
          sums[0] += x[i] * My[i];
          sums[1] += y[i] * Mx[i];
          sums[2] += std::abs(x[i] * My[i]);
        }
      Utilities::MPI::sum(sums, MPI_COMM_WORLD, sums);
      const double xMy = sums[0], yMx = sums[1], scale = sums[2];
      deallog << "  M^l symmetric at zero stress to 1e-13: "
              << check(std::abs(xMy - yMx) < 1e-13 * scale) << std::endl;
    }
}
