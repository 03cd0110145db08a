#ifndef gmpm_parameters_implicit_solver_h
#define gmpm_parameters_implicit_solver_h

#include <deal.II/base/parameter_handler.h>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    enum class ForcingTerm
    {
      /** eta = gamma in every Newton iteration, Eqs. (103)-(104). */
      constant,
      /** Eisenstat-Walker choice 2: eta_k = 0.9 (|F_k| / |F_k-1|)^2. */
      eisenstat_walker
    };

    enum class Preconditioner
    {
      none,
      /** Weighted Jacobi on the simplified residual, Section 7.1. */
      weighted_jacobi,
      /**
       * The paper's matrix-free multilevel V-cycle, Section 7.2: weighted
       * Jacobi on the fine level and on coarse levels built from coarse
       * particles (CoarseParticleLevels).
       */
      multilevel,
      /**
       * Smoothed-aggregation algebraic multigrid (Trilinos ML) on the
       * probed Jacobian of the simplified residual.
       */
      algebraic_multigrid,
      /**
       * Galerkin geometric multigrid on the probed Jacobian: levels of
       * twice the grid spacing, bilinear prolongation, weighted Jacobi.
       */
      geometric_multigrid,
      /**
       * Sparse LU (Amesos KLU) of the probed Jacobian: exact on the probed
       * branch.
       */
      direct,
      /**
       * Incomplete LU ILU(k) (Trilinos Ifpack) of the probed Jacobian: the
       * factors keep the entries within k levels of fill.
       */
      incomplete_lu
    };

    /** The smoother of the geometric multigrid's levels. */
    enum class MultigridSmoother
    {
      /** Chebyshev of degree 2 on [lambda_max / 7, 1.1 lambda_max]. */
      chebyshev,
      /** One incomplete LU application before and after the correction. */
      incomplete_lu
    };

    /** The operator J of the Newton equations J dv = -F, Eq. (97), that
     *  GMRES applies. */
    enum class KrylovOperator
    {
      /** J r by the finite difference (101) of the Newton residual. */
      matrix_free,
      /**
       * J r by the Jacobian the preconditioner is built on (probed, or
       * composed by iterate), as old as the preconditioner.
       */
      probed_jacobian
    };

    /** What the preconditioner becomes when the unknowns change (a node
     *  enters or leaves a grain's footprint). */
    enum class FootprintChange
    {
      /** Probed anew in that step. */
      rebuild,
      /**
       * Kept for the unknowns that remain; a new unknown is scaled by its
       * lumped mass.
       */
      carry_over
    };

    /** How far along the Newton direction each iterate goes (NOX). */
    enum class LineSearch
    {
      /** The whole Newton update. */
      full_step,
      /** Halve the step until ||F|| decreases. */
      backtrack,
      /**
       * Minimise a quadratic, then cubic, model of ||F||^2 along the
       * direction until the Armijo-Goldstein condition holds.
       */
      polynomial
    };

    /** Which operator the preconditioners approximate. */
    enum class PreconditionerCoupling
    {
      /**
       * The simplified residual (114): contact with the centre-of-mass
       * velocities of the Newton iterate frozen, each grain corrected on
       * its own, so that grains decouple (the paper's choice).
       */
      per_grain,
      /**
       * The Newton residual (105) linearized on its contact branch: grains
       * that share a node stay coupled there through the centre-of-mass
       * velocity (50), bonded grains move together.
       */
      contact,
      /**
       * As contact, recomposed at every Newton iterate: the grains'
       * Jacobian without contact and walls (probed per rebuild interval)
       * times the Jacobian of the corrections on the iterate's branch.
       */
      contact_by_iterate
    };

    /**
     * Subsection "Implicit solver": the theta scheme (38)-(43) and its
     * Jacobian-free Newton-Krylov solution (Sections 5-8.2). Used when
     * "Time integration/Integrator" is implicit.
     */
    struct ImplicitSolver
    {
      /** theta in Eqs. (38)-(41), 1/2 <= theta <= 1. */
      double theta;
      /** tol in Eq. (96). */
      double tolerance;
      /** V_char in F_scale = V_char sum_p m_p, Eq. (106) (m/s). */
      double       characteristic_velocity;
      unsigned int max_newton_iterations;
      /** Krylov vectors (GMRES iterations) per Newton iteration. */
      unsigned int max_linear_iterations;
      ForcingTerm  forcing_term_method;
      LineSearch   line_search;
      /** gamma in Eq. (103). */
      double forcing_term;
      /** b in the finite-difference step (102). */
      double         perturbation;
      KrylovOperator krylov_operator;
      /** With the probed Jacobian: the largest ||F_k+1|| / ||F_k|| of a
       *  Newton iteration before the solve goes on matrix-free. */
      double                 probed_jacobian_contraction;
      Preconditioner         preconditioner;
      PreconditionerCoupling preconditioner_coupling;
      unsigned int           jacobi_sweeps;
      /** w in Eq. (112). */
      double jacobi_weight;
      /** Whether the multilevel V-cycle smooths again after each coarse
       *  correction. */
      bool multilevel_post_smoothing;
      /** Most levels of the geometric multigrid or of the multilevel
       *  V-cycle, the fine one included. */
      unsigned int multigrid_levels;
      /** k of ILU(k) for Preconditioner = incomplete LU and the
       *  incomplete LU smoother. */
      unsigned int      incomplete_lu_fill_level;
      MultigridSmoother multigrid_smoother;
      /** Steps between probings of the preconditioner. */
      unsigned int rebuild_interval;
      /** GMRES iterations per Newton iteration in a step above which the
       *  next step probes again; 0 = the interval alone. */
      double          rebuild_threshold;
      FootprintChange footprint_change;
      /** With contact by iterate: GMRES iterations of the last solve up to
       *  which the composed Jacobian is kept for the next Newton iterate;
       *  0 = composed at every iterate. */
      unsigned int refresh_threshold;
      /** k in dt <= k dt_exp (Tables III, V, VII). */
      double max_time_step_factor;
      /** Halvings of dt allowed in one step after Newton fails (8.2). */
      unsigned int max_halvings;
      /** Largest (E^n - W^n - E^0) / E_s accepted, Eqs. (89)-(90); 0 = no
       *  check. */
      double energy_bound_tolerance;

      static void
      declare_parameters(ParameterHandler &prm);
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace parameters
} // namespace gmpm

#endif
