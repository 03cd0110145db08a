#ifndef gmpm_solvers_nonlinear_system_h
#define gmpm_solvers_nonlinear_system_h

#include <mpi.h>
#include <vector>

namespace gmpm
{
  namespace solvers
  {
    /**
     * A distributed nonlinear system F(x) = 0 as the Newton-Krylov solver
     * sees it (Section 5): each rank owns n_local_unknowns() entries of x
     * and F. Every member is collective.
     */
    class NonlinearSystem
    {
    public:
      /** Which residual to evaluate. */
      enum class Residual
      {
        /**
         * The Newton residual F, Eq. (105). It also records what the other
         * kinds keep from this point: its branch of the piecewise smooth F
         * (contact decisions) and the contact centre-of-mass velocities.
         */
        newton,
        /**
         * F at a perturbation of the point of the last newton evaluation,
         * on that point's branch (for J r).
         */
        linearized,
        /**
         * The simplified residual F~ of Eq. (114), with the centre-of-mass
         * velocities of the point of the last newton evaluation, on its
         * branch (for the preconditioner).
         */
        simplified
      };

      virtual ~NonlinearSystem() = default;

      virtual unsigned int
      n_local_unknowns() const = 0;

      /**
       * @p F = residual at @p x. Must not change the committed state:
       * evaluating twice at the same x gives the same F.
       */
      virtual void
      residual(const double *x, double *F, const Residual kind) = 0;

      /**
       * Probing colour of local unknown @p i: two unknowns of one colour
       * never enter the same row of the simplified residual's Jacobian.
       */
      virtual unsigned int
      colour(const unsigned int i) const = 0;

      /** Number of probing colours (the same on every rank). */
      virtual unsigned int
      n_colours() const = 0;

      /**
       * A positive stand-in for the diagonal of the Jacobian at @p i,
       * used where probing gives a non-positive entry (the lumped mass).
       */
      virtual double
      fallback_diagonal(const unsigned int i) const = 0;
    };


    /**
     * Finite-difference step for J r ~ (F(x + eps r) - F(x)) / eps,
     * Eqs. (101)-(102): eps = b (sum_i |x_i| / N + v_char) / ||r||_2, so
     * that eps r has the size b times the mean velocity; v_char keeps the
     * step finite for a body at rest. Zero if r = 0. Collective.
     */
    double
    finite_difference_step(const std::vector<double> &x,
                           const std::vector<double> &r,
                           const double               b,
                           const double               v_char,
                           const MPI_Comm             communicator);

    /**
     * Diagonal of the Jacobian of the simplified residual at @p x by
     * probing, Eq. (115): one residual evaluation per colour with the unit
     * vectors of that colour summed. @p F0 is the simplified residual at
     * @p x, after a newton evaluation at @p x. Entries that come out
     * non-positive or non-finite take fallback_diagonal(). Collective.
     */
    std::vector<double>
    probe_diagonal(NonlinearSystem           &system,
                   const std::vector<double> &x,
                   const std::vector<double> &F0,
                   const double               b,
                   const double               v_char,
                   const MPI_Comm             communicator);
  } // namespace solvers
} // namespace gmpm

#endif
