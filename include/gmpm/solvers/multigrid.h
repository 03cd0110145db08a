#ifndef gmpm_solvers_multigrid_h
#define gmpm_solvers_multigrid_h

#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/solvers/nonlinear_system.h>
#include <gmpm/solvers/probed_jacobian.h>

#include <memory>
#include <vector>

class Epetra_Operator;

namespace gmpm
{
  namespace solvers
  {
    /**
     * Smoothed-aggregation algebraic multigrid (Trilinos ML) of the probed
     * Jacobian @p jacobian of @p system, which must outlive it:
     * ApplyInverse() is one V-cycle with three Chebyshev sweeps before and
     * after the coarse correction on each level and a direct solve on the
     * coarsest. Aggregates keep the velocity components of a node together;
     * the near null space is the rigid-body modes of the lattice (the
     * translations only if a direction is periodic). Collective.
     */
    std::unique_ptr<Epetra_Operator>
    algebraic_multigrid(const ProbedJacobian  &jacobian,
                        const NonlinearSystem &system);


    /**
     * The prolongation from the lattice of twice the spacing to the lattice
     * of the unknowns @p fine: bilinear (trilinear in 3D) interpolation per
     * block and component, so a coarse unknown belongs to one grain and
     * one velocity component, like the fine ones. The coarse unknowns are
     * the coarse nodes some fine unknown interpolates from; each is owned
     * by the rank that owns the fine unknown at the same node, or else by
     * the lowest rank that interpolates from it.
     */
    struct Prolongation
    {
      /** Rows: the fine unknowns; columns: the coarse unknowns. */
      std::shared_ptr<Epetra_CrsMatrix> matrix;
      /** The coarse unknowns owned by this rank, in their global order. */
      std::vector<NonlinearSystem::Location> coarse;
      /** The coarse lattice. */
      NonlinearSystem::Lattice lattice;
    };

    /**
     * Prolongation from the lattice coarser than @p lattice by 2 to the
     * unknowns at @p fine (local, in the order of the rows of the fine
     * operator, whose row map is @p row_map); the unknowns marked in
     * @p fixed (if not empty) get no interpolation. Empty (no matrix) if a
     * periodic direction has an odd number of cells. Collective.
     */
    Prolongation
    prolongation(const std::vector<NonlinearSystem::Location> &fine,
                 const NonlinearSystem::Lattice               &lattice,
                 const Epetra_Map                             &row_map,
                 const std::vector<bool>                      &fixed = {});


    /**
     * Galerkin geometric multigrid of the probed Jacobian @p jacobian of
     * @p system, which must outlive it: levels of twice the spacing each,
     * with the Prolongation P between them and the coarse operators
     * A_l+1 = P^T A_l P. The fixed unknowns (rows of the diagonal alone:
     * nodes a wall holds) are solved first and left out of the hierarchy.
     * ApplyInverse() is one V-cycle from zero with a smoother before and
     * after the coarse correction on each level and a direct solve (Amesos
     * KLU) on the coarsest: by default Chebyshev of degree 2 on
     * [lambda_max / 7, 1.1 lambda_max] of D^-1 A (lambda_max by power
     * iteration), with which nothing depends on the partition, so 1 and N
     * ranks give the same V-cycle to round-off; or one application of the
     * level's ILU(@p fill_level) (incomplete_lu(), factored per rank).
     * Coarsening stops at @p max_levels levels or when the coarsest level
     * has at most 500 unknowns (@p max_levels = 1: the direct solve of the
     * whole Jacobian). Collective.
     */
    std::unique_ptr<Epetra_Operator>
    geometric_multigrid(const ProbedJacobian               &jacobian,
                        const NonlinearSystem              &system,
                        const unsigned int                  max_levels,
                        const parameters::MultigridSmoother smoother =
                          parameters::MultigridSmoother::chebyshev,
                        const unsigned int fill_level = 0);
  } // namespace solvers
} // namespace gmpm

#endif
