// The paper's multilevel V-cycle (Section 7.2, solvers::coarse_vcycle) as
// a stand-alone solver on the coarse-particle levels of an elastic block
// (CoarseParticleLevels): the block fills n^dim cells of an (n + 8)^dim
// grid with 2^dim points per cell, T with lambda = mu = 1, density 1, cell
// size 1 and theta dt = 10, so that the stiffness is about 300 times the
// lumped mass on the grid of the run and 75 times on level 1, where the
// V-cycle solves M^1 y = b (b smooth and rough parts) by y += V(b - M^1 y)
// down to the coarsest level, 12 cycles:
//
// - 2D, n = 32, 64, 128: the residual falls in every cycle, by a mean
//   factor below 0.35 with post-smoothing (measured 0.31, 0.30, 0.29) and
//   below 0.6 without (the paper's defect correction: 0.53, 0.51, 0.51);
// - 3D, n = 8, 16, 24: below 0.75 (0.69, 0.49, 0.36) and 0.8 (0.76, 0.61,
//   0.57); here lambda_max(D^-1 M^l) is about 3.1 (2.4 in 2D), so the
//   paper's w = 0.67 would diverge (measured 3.16 and 1.2 per cycle):
//   coarse_vcycle() caps the weight at 1.8 / lambda_max;
// - no factor grows by more than 10 % with n;
// - weighted Jacobi on level 1 alone converges far more slowly (0.82 in
//   2D, 0.94 in 3D): the coarse levels do the work.
// The factors are printed to two digits.
//@ label debug

#include <gmpm/multilevel/coarse_particle_levels.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>

#include "tests.h"

using namespace gmpm;
using Location = solvers::NonlinearSystem::Location;


double
norm(const std::vector<double> &v)
{
  double s = 0;
  for (const double x : v)
    s += x * x;
  return std::sqrt(s);
}


/** Mean residual reduction per cycle over 12 cycles. */
template <int dim>
double
convergence_factor(const unsigned int n,
                   const unsigned int n_levels,
                   const bool         post_smoothing,
                   bool              &monotone)
{
  using Levels = CoarseParticleLevels<dim>;
  constexpr unsigned int                          per_cell = 1u << dim;
  const unsigned int                              n_cells  = n + 8;
  std::vector<typename Levels::FinePoint>         points;
  std::map<std::array<unsigned int, dim>, double> fine_mass;
  for (unsigned int c = 0; c < std::pow(n, dim); ++c)
    for (unsigned int q = 0; q < per_cell; ++q)
      {
        typename Levels::FinePoint p;
        p.grain  = 0;
        p.mass   = 1. / per_cell;
        p.volume = 1. / per_cell;
        for (unsigned int d = 0; d < dim; ++d)
          {
            p.cell[d] = 4 + (c / static_cast<unsigned int>(std::pow(n, d))) % n;
            p.xi[d]   = 0.25 + 0.5 * ((q >> d) & 1);
          }
        points.push_back(p);
        // The fine lumped mass (36) at the cell's nodes.
        for (unsigned int k = 0; k < per_cell; ++k)
          {
            std::array<unsigned int, dim> node;
            double                        N = 1;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int side = (k >> d) & 1;
                node[d]                 = p.cell[d] + side;
                N *= side ? p.xi[d] : 1 - p.xi[d];
              }
            fine_mass[node] += p.mass * N;
          }
      }
  std::vector<Location> unknowns;
  std::vector<double>   mass;
  for (const auto &[node, m] : fine_mass)
    for (unsigned int c = 0; c < dim; ++c)
      {
        Location u{0, {{0, 0, 0}}, c};
        std::copy(node.begin(), node.end(), u.node.begin());
        unknowns.push_back(u);
        mass.push_back(m);
      }
  solvers::NonlinearSystem::Lattice lattice;
  lattice.dim = dim;
  for (unsigned int d = 0; d < dim; ++d)
    {
      lattice.n_cells[d] = n_cells;
      lattice.spacing[d] = 1;
    }
  const Levels levels(
    points, {{1., 1.}}, lattice, unknowns, mass, 10., n_levels, MPI_COMM_SELF);

  const unsigned int  size = levels.n_unknowns(1);
  std::vector<double> b(size), y(size, 0.), r, My;
  for (unsigned int i = 0; i < size; ++i)
    {
      const auto at = levels.location(1, i);
      b[i]          = std::sin(0.1 * at.first[0] + 0.2 * at.first[1] +
                      0.3 * at.first[dim - 1] + at.second) +
             (i % 3 == 0 ? 0.5 : -0.2);
    }
  const solvers::VCycleSmoothing smoothing{0.67, 2, post_smoothing};
  r                             = b;
  const double r0               = norm(r);
  double       last             = r0;
  monotone                      = true;
  constexpr unsigned int cycles = 12;
  for (unsigned int k = 0; k < cycles; ++k)
    {
      const std::vector<double> z =
        solvers::coarse_vcycle(levels, 1, r, smoothing);
      for (unsigned int i = 0; i < size; ++i)
        y[i] += z[i];
      levels.vmult(1, y, My);
      for (unsigned int i = 0; i < size; ++i)
        r[i] = b[i] - My[i];
      monotone = monotone && norm(r) < last;
      last     = norm(r);
    }
  return std::pow(last / r0, 1. / cycles);
}


template <int dim>
void
report(const std::vector<unsigned int> &sizes,
       const double                     bound_post,
       const double                     bound_paper)
{
  for (const bool post : {true, false})
    {
      std::vector<double> factors;
      bool                all_monotone = true;
      deallog << dim << "D " << std::fixed << std::setprecision(2)
              << (post ? "with post-smoothing" : "without (the paper's)")
              << ": factors";
      for (const unsigned int n : sizes)
        {
          bool monotone;
          factors.push_back(convergence_factor<dim>(n, 10, post, monotone));
          all_monotone = all_monotone && monotone;
          deallog << ' ' << factors.back();
        }
      const double bound = post ? bound_post : bound_paper;
      deallog << " at n =";
      for (const unsigned int n : sizes)
        deallog << ' ' << n;
      deallog << std::endl
              << "  residual falls in every cycle: " << check(all_monotone)
              << "; below " << bound << ": "
              << check(*std::max_element(factors.begin(), factors.end()) <
                       bound)
              << "; grows by < 10 % over the sizes: "
              << check(factors.back() < 1.1 * factors.front()) << std::endl;
    }
  bool         monotone;
  const double jacobi = convergence_factor<dim>(sizes[1], 2, true, monotone);
  deallog << dim << "D weighted Jacobi on level 1 alone at n = " << sizes[1]
          << ": factor " << jacobi << ", above 0.75: " << check(jacobi > 0.75)
          << std::endl;
}


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  report<2>({32, 64, 128}, 0.35, 0.6);
  report<3>({8, 16, 24}, 0.75, 0.8);
}
