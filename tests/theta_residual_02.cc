// The commit of an implicit theta step reuses the grid force of the last
// residual evaluation when that evaluation was at the solution x (NOX
// evaluates the residual at its solution last), on two bonded elastic
// disks that touch, under gravity, between walls (the grains carry nodal
// stress for the bond check, Eq. (12)):
//
// - after a newton evaluation at x, and after a newton then a simplified
//   evaluation at x, the commit assembles no grid force;
// - after an evaluation at another state it assembles one;
// - all three end in the same material points, the same grid velocities
//   v^1 and the same ledgers, bit for bit, on every rank (the commit's
//   choice is collective). The velocities x are perturbed by the local
//   index of each unknown, so 1 and 2 ranks commit different states.
//@ label debug

#include <gmpm/integrators/theta_residual.h>
#include <gmpm/solvers/nonlinear_system.h>

#include "step_scene.h"
#include "tests.h"

using gmpm::solvers::NonlinearSystem;

namespace
{
  constexpr int dim = 2;

  /** What a commit leaves behind, and how many grid forces it assembled. */
  struct Committed
  {
    std::vector<double> state;
    unsigned long       assembled;
    double              theta_dissipation;
    bool                nodal_stress;
  };

  enum class Before
  {
    newton_at_x,
    simplified_at_x,
    other_state
  };

  Committed
  commit_after(const Before before)
  {
    StepScene<dim> scene("theta_residual_02.prm",
                         StepScene<dim>::ContactFields::normals);
    const double   dt =
      2.5 * 0.25 * scene.grid.cell_size()[0] / scene.max_wave_speed();
    gmpm::ThetaResidual<dim> residual(scene.context, scene.grains, dt, 0.5);
    const unsigned int       n = residual.n_local_unknowns();
    std::vector<double>      x = residual.initial_guess();
    for (unsigned int j = 0; j < n; ++j)
      x[j] += 0.05 * std::sin(1. + j);
    std::vector<double> F(n), shifted(x);
    for (double &s : shifted)
      s *= 1.01;
    residual.residual(x.data(), F.data(), NonlinearSystem::Residual::newton);
    if (before == Before::simplified_at_x)
      residual.residual(x.data(),
                        F.data(),
                        NonlinearSystem::Residual::simplified);
    if (before == Before::other_state)
      residual.residual(shifted.data(),
                        F.data(),
                        NonlinearSystem::Residual::newton);
    const unsigned long    count  = scene.transfer.assembled_force_count();
    const gmpm::StepReport report = residual.commit(x);

    Committed c;
    c.assembled         = scene.transfer.assembled_force_count() - count;
    c.theta_dissipation = report.theta_dissipation;
    c.nodal_stress      = scene.grains[0]->has_stress();
    for (const auto &p : scene.points.handler())
      for (const double q : p.get_properties())
        c.state.push_back(q);
    for (const auto &grain : scene.grains)
      for (unsigned int i = 0; i < grain->new_velocity().locally_owned_size();
           ++i)
        c.state.push_back(grain->new_velocity().local_element(i));
    c.state.push_back(report.grain_contact.normal_work);
    c.state.push_back(report.grain_contact.friction_work);
    c.state.push_back(report.walls.normal_work);
    c.state.push_back(report.grain_contact.bond_work);
    c.state.push_back(report.plastic_dissipation);
    c.state.push_back(report.theta_dissipation);
    return c;
  }

  bool
  on_every_rank(const bool condition)
  {
    return Utilities::MPI::min(condition ? 1u : 0u, MPI_COMM_WORLD) == 1;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit log(argc, argv);
  write_file("theta_residual_02.prm",
             two_disks_prm() + "subsection Contact\n"
                               "  set Bond strength = 1e9\n"
                               "end\n"
                               "subsection Boundary\n"
                               "  set Left  = wall\n"
                               "  set Right = wall\n"
                               "end\n");
  const Committed after_newton     = commit_after(Before::newton_at_x);
  const Committed after_simplified = commit_after(Before::simplified_at_x);
  const Committed after_other      = commit_after(Before::other_state);

  deallog << "grid forces assembled by the commit after a newton evaluation "
             "at x: "
          << after_newton.assembled
          << ", after a simplified one at x: " << after_simplified.assembled
          << ", after one at another state: " << after_other.assembled
          << std::endl;
  deallog << "values compared: "
          << Utilities::MPI::sum(after_other.state.size(), MPI_COMM_WORLD)
          << std::endl;
  deallog << "same points, v^1 and ledgers bit for bit after a newton "
             "evaluation at x: "
          << check(on_every_rank(after_newton.state == after_other.state))
          << std::endl;
  deallog << "after a simplified evaluation at x: "
          << check(on_every_rank(after_simplified.state == after_other.state))
          << std::endl;
  deallog << "the grains carry nodal stress: "
          << check(after_other.nodal_stress) << std::endl;
  deallog << std::setprecision(4)
          << "theta dissipation before the factor (J/m) = "
          << Utilities::MPI::sum(after_other.theta_dissipation, MPI_COMM_WORLD)
          << std::endl;
}
