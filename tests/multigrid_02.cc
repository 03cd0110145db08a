// The preconditioned operator with contact coupling ('Preconditioner
// coupling = contact'), on a soft block (E = 10 MPa) under a bonded plate
// 1000 x stiffer, resting on a sticking wall under gravity, at 100 dt_exp
// of the plate (48^2 cells):
//
// - the two grains share a node, so they get different colour classes and
//   the probing takes twice the colours of the per-grain operator;
// - the Jacobian assembled by probing the linearized Newton residual
//   equals the matrix-free J r of GMRES, (F(x + eps r) - F(x)) / eps on
//   the branch of x, to the finite-difference truncation (bound 1e-5);
//   the per-grain Jacobian of the simplified residual (114) misses the
//   bond and differs from it by 20 % (bound 10 %);
// - as a stand-alone solver of J y = b, the geometric multigrid V-cycle
//   built on the coupled Jacobian reduces the residual by a factor below
//   0.3 per cycle (measured 0.25); built on the per-grain Jacobian it
//   diverges (factor 140, bound 10);
// - on two blocks touching directly and across a periodic side, with
//   friction (10 dt_exp), the coupled Jacobian equals J r of GMRES to the
//   finite-difference truncation too (bound 1e-5; 32 periodic cells, 5
//   node colours along x: with 3, nodes 30 and 0 shared the colour and
//   the row of node 31, and the error was 8 %): the coupling through the
//   periodic images of the nodes;
// - 'Preconditioner coupling = contact by iterate' composes the same
//   Jacobian from the grains' uncorrected one (probed with the per-grain
//   colours) and the node-local Jacobian C of the contact, bond and wall
//   corrections: J = M - C (M - J_u). It equals J r of GMRES to the
//   finite-difference truncation on both scenes (bound 1e-5), and its
//   V-cycle converges as the coupled one's (bound 0.3).
//@ label debug

#include <gmpm/integrators/theta_residual.h>
#include <gmpm/solvers/multigrid.h>
#include <gmpm/solvers/probed_jacobian.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_Operator.h>
#include <Epetra_Vector.h>

#include "probed_operators.h"
#include "scenes.h"
#include "step_scene.h"
#include "tests.h"

using gmpm::solvers::NonlinearSystem;
int
main(int argc, char **argv)
{
  MPILogInit  log(argc, argv);
  TwoGrains   scene("multigrid_02.prm", bonded_plate_scene(48), 100);
  const auto &per_grain = *scene.residual[0];
  const auto &coupled   = *scene.residual[1];
  deallog << "unknowns: "
          << Utilities::MPI::sum<unsigned int>(scene.x.size(), MPI_COMM_WORLD)
          << ", colours per grain / contact: " << per_grain.n_colours() << " / "
          << coupled.n_colours() << std::endl;
  deallog << "contact coupling probes twice the colours: "
          << check(coupled.n_colours() == 2 * per_grain.n_colours())
          << std::endl;
  deallog << "stored entries per grain / contact: "
          << scene.jacobian[0]->n_nonzeros() << " / "
          << scene.jacobian[1]->n_nonzeros() << std::endl;

  const std::vector<double> r           = pseudo_random(*scene.jacobian[0], 1);
  const std::vector<double> matrix_free = scene.matrix_free(r);
  for (unsigned int c = 0; c < 3; ++c)
    {
      std::vector<double> Jr, difference(r.size());
      scene.jacobian[c]->vmult(r, Jr);
      for (unsigned int i = 0; i < r.size(); ++i)
        difference[i] = Jr[i] - matrix_free[i];
      const double relative = norm(difference) / norm(matrix_free);
      deallog << (c == 0 ? "per grain" :
                  c == 1 ? "contact" :
                           "contact by iterate")
              << ": ||J r - (F(x + eps r) - F(x)) / eps|| / ||J r|| "
              << (c == 0 ? "> 0.1: " : "< 1e-5: ")
              << check(c == 0 ? relative > 0.1 : relative < 1e-5) << " ("
              << std::setprecision(2) << relative << ")" << std::setprecision(6)
              << std::endl;
    }

  for (unsigned int c = 0; c < 3; ++c)
    {
      const auto   V = gmpm::solvers::geometric_multigrid(*scene.jacobian[c],
                                                        *scene.residual[c],
                                                        10);
      const double factor = convergence_factor(*scene.jacobian[1], *V);
      deallog << "V-cycle of the "
              << (c == 0 ? "per-grain Jacobian on J: factor > 10: " :
                  c == 1 ? "coupled Jacobian on J: factor < 0.3: " :
                           "by-iterate Jacobian on J: factor < 0.3: ")
              << check(c == 0 ? factor > 10 : factor < 0.3) << " ("
              << std::setprecision(2) << factor << ")" << std::setprecision(6)
              << std::endl;
    }

  // Two blocks in contact both directly and across a periodic side, with
  // friction, at 10 dt_exp: the coupling through periodic images.
  TwoGrains                 blocks("multigrid_02.prm",
                   periodic_blocks_scene() + elastic_material("block", "10e6"),
                   10);
  const std::vector<double> q        = pseudo_random(*blocks.jacobian[0], 2);
  const std::vector<double> expected = blocks.matrix_free(q);
  for (unsigned int c = 1; c < 3; ++c)
    {
      std::vector<double> Jr, difference(blocks.x.size());
      blocks.jacobian[c]->vmult(q, Jr);
      for (unsigned int i = 0; i < q.size(); ++i)
        difference[i] = Jr[i] - expected[i];
      const double relative = norm(difference) / norm(expected);
      deallog << "periodic blocks: colours " << blocks.residual[c]->n_colours()
              << (c == 1 ? ", contact" : ", contact by iterate")
              << ": ||J r - (F(x + eps r) - F(x)) / eps|| / ||J r|| < 1e-5: "
              << check(relative < 1e-5) << " (" << std::setprecision(2)
              << relative << ")" << std::setprecision(6) << std::endl;
    }
}
