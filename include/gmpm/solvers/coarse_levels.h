#ifndef gmpm_solvers_coarse_levels_h
#define gmpm_solvers_coarse_levels_h

#include <vector>

namespace gmpm
{
  namespace solvers
  {
    /**
     * The coarse levels of the multilevel preconditioner of Section 7.2 as
     * its V-cycle sees them. Level 0 is the unknowns of the nonlinear
     * system (distributed over the ranks); level l >= 1 has its own
     * unknowns on a grid of 2^l times the spacing and the operator M^l of
     * Eq. (118). Every level is distributed: its vectors hold this rank's
     * owned unknowns, and vmult(), restrict_defect(), prolongate() and
     * hold() are collective.
     */
    class CoarseLevels
    {
    public:
      virtual ~CoarseLevels() = default;

      /**
       * Hold the unknowns of level 0 marked in @p fixed (this rank's; rows
       * of the diagonal alone, nodes a wall holds) and, on each coarse
       * level, the unknowns of the same component that a held unknown of
       * the level below interpolates from along the coarse grid line
       * (plane) normal to that component through it, if there is one:
       * held unknowns take no part in restriction, smoothing and
       * correction, as a wall keeps the coarse grain from moving through
       * it. Collective.
       */
      virtual void
      hold(const std::vector<bool> &fixed) = 0;

      /** The coarsest level: 0 if there is none. */
      virtual unsigned int
      n_levels() const = 0;

      /** This rank's unknowns of coarse level @p level >= 1. */
      virtual unsigned int
      n_unknowns(const unsigned int level) const = 0;

      /** @p My = M^l @p y on coarse level @p level, Eq. (118).
       *  Collective. */
      virtual void
      vmult(const unsigned int         level,
            const std::vector<double> &y,
            std::vector<double>       &My) const = 0;

      /** The diagonal of M^l on coarse level @p level (positive). */
      virtual const std::vector<double> &
      diagonal(const unsigned int level) const = 0;

      /**
       * An estimate of the largest eigenvalue of D^-1 M^l on coarse level
       * @p level (power iteration): weighted Jacobi converges on that
       * level only for w below 2 / lambda_max.
       */
      virtual double
      max_eigenvalue(const unsigned int level) const = 0;

      /**
       * @p coarse = the mass-weighted restriction of the defect @p fine of
       * level @p level - 1 to level @p level (for level 1, @p fine holds
       * this rank's unknowns of the system). Collective.
       */
      virtual void
      restrict_defect(const unsigned int         level,
                      const std::vector<double> &fine,
                      std::vector<double>       &coarse) const = 0;

      /**
       * @p fine += P @p coarse: bilinear (trilinear in 3D) prolongation
       * from level @p level to level @p level - 1 (for level 1, to this
       * rank's unknowns of the system). Collective.
       */
      virtual void
      prolongate(const unsigned int         level,
                 const std::vector<double> &coarse,
                 std::vector<double>       &fine) const = 0;
    };


    /** The smoothing of the multilevel V-cycle on every level. */
    struct VCycleSmoothing
    {
      /** w of Eq. (112). */
      double weight;
      /** Weighted Jacobi sweeps before the coarse correction. */
      unsigned int sweeps;
      /** Whether the sweeps run again after it. */
      bool post_smoothing;
    };

    /**
     * One V-cycle (116)-(118) for M^l y = @p s on coarse level @p l >= 1:
     * weighted Jacobi sweeps from y = 0 with the diagonal of M^l and the
     * weight min(w, 1.8 / lambda_max), so that every mode is damped,
     * |1 - w lambda| <= 0.8 (in 3D the stiffness of Q1 on particles has
     * lambda_max(D^-1 M) near 3.1, where w = 0.67 diverges); then, if
     * there is a coarser level, the defect (117) s - M^l y restricted to
     * it, the V-cycle there, its correction prolonged and added, and with
     * post_smoothing the sweeps again. Collective: each rank smooths its
     * own unknowns of every level.
     */
    std::vector<double>
    coarse_vcycle(const CoarseLevels        &levels,
                  const unsigned int         l,
                  const std::vector<double> &s,
                  const VCycleSmoothing     &smoothing);
  } // namespace solvers
} // namespace gmpm

#endif
