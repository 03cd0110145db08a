// The implicit solver's operators with uGIMP shape functions (Geometry/
// Shape functions = uGIMP), on the soft block under a bonded plate 1000 x
// stiffer of multigrid_02, resting on a sticking wall under gravity, at
// 100 dt_exp of the plate (48^2 cells):
//
// - a point touches 3 nodes per direction, so two unknowns are coupled up
//   to 2 nodes apart and the probing needs 5 colours per direction: 50
//   per grain in 2D (linear: 18), 100 with contact coupling;
// - the Jacobian assembled by probing the linearized Newton residual
//   equals the matrix-free J r of GMRES, (F(x + eps r) - F(x)) / eps, to
//   the finite-difference truncation (bound 1e-5): the point stencils
//   that place the probed entries cover every coupling; so does the
//   Jacobian composed by 'Preconditioner coupling = contact by iterate';
// - it stores about (5/3)^2 of the linear operator's entries per row;
// - the geometric multigrid V-cycle built on it (bilinear prolongation
//   between the grid's levels, as for linear shape functions) reduces the
//   residual of J y = b by a factor below 0.35 per cycle as a stand-alone
//   solver.
//@ label debug

#include <gmpm/solvers/multigrid.h>

#include "probed_operators.h"
#include "scenes.h"

namespace
{
  std::string
  with_gimp(std::string text)
  {
    const std::string geometry = "subsection Geometry\n";
    text.insert(text.find(geometry) + geometry.size(),
                "  set Shape functions = uGIMP\n");
    return text;
  }
} // namespace


int
main(int argc, char **argv)
{
  MPILogInit  log(argc, argv);
  TwoGrains   linear("gimp_operators_01.prm", bonded_plate_scene(48), 100);
  TwoGrains   gimp("gimp_operators_01.prm",
                 with_gimp(bonded_plate_scene(48)),
                 100);
  const auto &per_grain = *gimp.residual[0];
  const auto &coupled   = *gimp.residual[1];
  deallog << "uGIMP unknowns: "
          << Utilities::MPI::sum<unsigned int>(gimp.x.size(), MPI_COMM_WORLD)
          << " (linear "
          << Utilities::MPI::sum<unsigned int>(linear.x.size(), MPI_COMM_WORLD)
          << "), colours per grain / contact: " << per_grain.n_colours()
          << " / " << coupled.n_colours() << std::endl;
  deallog << "25 colours per component and grain class: "
          << check(per_grain.n_colours() == 50 && coupled.n_colours() == 100 &&
                   linear.residual[0]->n_colours() == 18)
          << std::endl;
  const double ratio =
    double(gimp.jacobian[1]->n_nonzeros()) / gimp.x.size() /
    (double(linear.jacobian[1]->n_nonzeros()) / linear.x.size());
  deallog << "entries per row against linear: " << std::setprecision(3) << ratio
          << ", between 2 and (5/3)^2 = 2.78: "
          << check(ratio > 2 && ratio < 25. / 9) << std::setprecision(6)
          << std::endl;

  const std::vector<double> r           = pseudo_random(*gimp.jacobian[1], 1);
  const std::vector<double> matrix_free = gimp.matrix_free(r);
  for (unsigned int c = 1; c < 3; ++c)
    {
      std::vector<double> Jr, difference(r.size());
      gimp.jacobian[c]->vmult(r, Jr);
      for (unsigned int i = 0; i < r.size(); ++i)
        difference[i] = Jr[i] - matrix_free[i];
      const double relative = norm(difference) / norm(matrix_free);
      deallog << (c == 1 ? "contact" : "contact by iterate")
              << ": ||J r - (F(x + eps r) - F(x)) / eps|| / ||J r|| < 1e-5: "
              << check(relative < 1e-5) << " (" << std::setprecision(2)
              << relative << ")" << std::setprecision(6) << std::endl;
    }

  const auto   V      = gmpm::solvers::geometric_multigrid(*gimp.jacobian[1],
                                                    *gimp.residual[1],
                                                    10);
  const double factor = convergence_factor(*gimp.jacobian[1], *V);
  deallog << "V-cycle of the coupled uGIMP Jacobian: factor < 0.35: "
          << check(factor < 0.35) << " (" << std::setprecision(2) << factor
          << ")" << std::setprecision(6) << std::endl;
}
