// The residual of the implicit theta step (Section 6) on two elastic disks
// that approach each other across one cell, under gravity, between walls:
//
// - it is free of side effects: evaluating F at x, then at other states of
//   every kind, then at x again gives the same F bit for bit, and no
//   material point changes;
// - the weighted Jacobi diagonal found by probing with colour-grouped unit
//   vectors, Eq. (115), takes 9 dim = 18 residual evaluations and equals
//   the diagonal found with one unit vector per unknown; they differ only
//   by the finite-difference truncation of the mildly nonlinear volume
//   update (39), bounded here by 1e-6 of the largest entry.
//@ label debug

#include <gmpm/integrators/theta_residual.h>
#include <gmpm/particles/point_properties.h>
#include <gmpm/solvers/nonlinear_system.h>

#include "step_scene.h"
#include "tests.h"

using gmpm::solvers::NonlinearSystem;

/** The same residual with one probing colour per unknown (serial). */
class OneColourPerUnknown : public NonlinearSystem
{
public:
  explicit OneColourPerUnknown(NonlinearSystem &system)
    : system(system)
  {}
  unsigned int
  n_local_unknowns() const override
  {
    return system.n_local_unknowns();
  }
  void
  residual(const double *x, double *F, const Residual kind) override
  {
    ++evaluations;
    system.residual(x, F, kind);
  }
  Residual
  preconditioned_residual() const override
  {
    return system.preconditioned_residual();
  }
  unsigned int
  colour(const unsigned int i) const override
  {
    return i;
  }
  unsigned int
  n_colours() const override
  {
    return system.n_local_unknowns();
  }
  double
  fallback_diagonal(const unsigned int i) const override
  {
    return system.fallback_diagonal(i);
  }
  unsigned int
  unknowns_per_node() const override
  {
    return system.unknowns_per_node();
  }
  Lattice
  lattice() const override
  {
    return system.lattice();
  }
  Location
  location(const unsigned int i) const override
  {
    return system.location(i);
  }
  /** Column c is unknown c: every row it changes (serial numbering). */
  void
  jacobian_entries(const unsigned int        c,
                   const double             *difference,
                   std::vector<MatrixEntry> &entries) override
  {
    for (unsigned int i = 0; i < n_local_unknowns(); ++i)
      if (difference[i] != 0)
        entries.push_back({i, c, difference[i]});
  }
  NonlinearSystem &system;
  unsigned int     evaluations = 0;
};


/** Counts the evaluations of the residual it forwards to. */
class Counted : public OneColourPerUnknown
{
public:
  using OneColourPerUnknown::OneColourPerUnknown;
  unsigned int
  colour(const unsigned int i) const override
  {
    return system.colour(i);
  }
  unsigned int
  n_colours() const override
  {
    return system.n_colours();
  }
  void
  jacobian_entries(const unsigned int        c,
                   const double             *difference,
                   std::vector<MatrixEntry> &entries) override
  {
    system.jacobian_entries(c, difference, entries);
  }
};


int
main(int argc, char **argv)
{
  MPILogInit    log(argc, argv);
  constexpr int dim = 2;
  write_file("theta_residual_01.prm", two_disks_prm());
  StepScene<dim> scene("theta_residual_01.prm",
                       StepScene<dim>::ContactFields::normals);
  const auto    &prm    = scene.prm;
  const auto    &points = scene.points;

  const double dt =
    2.5 * 0.25 * scene.grid.cell_size()[0] / scene.max_wave_speed();
  gmpm::ThetaResidual<dim> residual(scene.context, scene.grains, dt, 0.5);
  const unsigned int       n = residual.n_local_unknowns();
  std::vector<double>      x = residual.initial_guess();
  for (unsigned int j = 0; j < n; ++j)
    x[j] += 0.1 * std::sin(1. + j);

  // Side effects.
  std::vector<double> before;
  for (const auto &p : points.handler())
    {
      for (const double q : p.get_properties())
        before.push_back(q);
      for (unsigned int d = 0; d < dim; ++d)
        before.push_back(p.get_location()[d]);
    }
  std::vector<double> F1(n), F2(n), scratch(n), shifted(x);
  for (double &s : shifted)
    s *= 1.01;
  residual.residual(x.data(), F1.data(), NonlinearSystem::Residual::newton);
  residual.residual(shifted.data(),
                    scratch.data(),
                    NonlinearSystem::Residual::newton);
  residual.residual(x.data(),
                    scratch.data(),
                    NonlinearSystem::Residual::linearized);
  residual.residual(x.data(),
                    scratch.data(),
                    NonlinearSystem::Residual::simplified);
  residual.residual(x.data(), F2.data(), NonlinearSystem::Residual::newton);
  std::vector<double> after;
  for (const auto &p : points.handler())
    {
      for (const double q : p.get_properties())
        after.push_back(q);
      for (unsigned int d = 0; d < dim; ++d)
        after.push_back(p.get_location()[d]);
    }
  double F_norm = 0;
  for (const double f : F1)
    F_norm += f * f;
  // |F| in units of the scene's momentum scale (total mass x 1 m/s).
  const double F_relative = std::sqrt(F_norm) / residual.total_mass();
  deallog << "unknowns: " << n << std::endl;
  deallog << "|F| / (M 1 m/s) = " << std::setprecision(4) << F_relative
          << ", nonzero: " << check(F_relative > 1e-3) << std::endl;
  deallog << "same F bit for bit at the same x: " << check(F1 == F2)
          << std::endl;
  deallog << "material points unchanged: " << check(before == after)
          << std::endl;

  // Probing, Eq. (115).
  const double        b = prm.implicit_solver.perturbation;
  const double        v = prm.implicit_solver.characteristic_velocity;
  std::vector<double> F0(n);
  residual.residual(x.data(), F0.data(), NonlinearSystem::Residual::newton);
  residual.residual(x.data(), F0.data(), NonlinearSystem::Residual::simplified);
  Counted                   counted(residual);
  const std::vector<double> probed =
    gmpm::solvers::probe_diagonal(counted, x, F0, b, v, MPI_COMM_WORLD);
  OneColourPerUnknown       unit(residual);
  const std::vector<double> reference =
    gmpm::solvers::probe_diagonal(unit, x, F0, b, v, MPI_COMM_WORLD);
  double largest = 0, difference = 0;
  for (unsigned int j = 0; j < n; ++j)
    {
      largest    = std::max(largest, std::abs(reference[j]));
      difference = std::max(difference, std::abs(probed[j] - reference[j]));
    }
  deallog << "probing evaluations: " << counted.evaluations << std::endl;
  deallog << "unit-vector evaluations = unknowns: "
          << check(unit.evaluations == n) << std::endl;
  deallog << "max |D_probed - D_unit| / max |D_unit| < 1e-6: "
          << check(difference < 1e-6 * largest) << std::endl;
  deallog << "largest diagonal entry / (M / dt) = " << std::setprecision(4)
          << largest * dt / residual.total_mass() << std::endl;
}
