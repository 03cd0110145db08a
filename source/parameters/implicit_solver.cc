#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/parameters/pattern_tools.h>

#include <map>

namespace gmpm
{
  namespace parameters
  {
    void
    ImplicitSolver::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Implicit solver");
      {
        prm.declare_entry("Theta",
                          "0.5",
                          Patterns::Double(),
                          "theta of the implicit scheme, Eqs. (38)-(43) (-), "
                          "1/2 <= theta <= 1: 1/2 is centred (second order "
                          "for the grid equations) and conserves energy up "
                          "to the lumped-mass decrement, 1 is first order "
                          "and dissipative, Eq. (85).");
        prm.declare_entry(
          "Energy bound tolerance",
          "0.01",
          Patterns::Double(0),
          "With theta >= 1/2 the scheme keeps E^n <= E^0 + W^n, Eqs. "
          "(89)-(90), W^n the work done on the grains by walls, drivers, "
          "bonds and gravity; a statistics row with (E^n - W^n - E^0) / E_s "
          "above this tolerance stops the run with a message naming the "
          "step and the range of the point volume ratios V/V^0 (the bound "
          "assumes small strain: the linear material does no conservative "
          "work on large volume changes). 0 means no check (-).");
        prm.declare_entry("Tolerance",
                          "1e-6",
                          Patterns::Double(),
                          "Newton converges when ||F||_2 / F_scale < tol, "
                          "Eq. (96), with F the residual (105) times "
                          "theta dt (a momentum) and F_scale = V_char "
                          "sum_p m_p, Eq. (106) (-); > 0.");
        prm.declare_entry("Characteristic velocity",
                          "1",
                          Patterns::Double(),
                          "V_char in Eq. (106) and the velocity floor of the "
                          "finite-difference step (102) (m/s); > 0.");
        prm.declare_entry("Maximum Newton iterations",
                          "20",
                          Patterns::Integer(1),
                          "Newton iterations before the time step is halved "
                          "and the step retried (Section 8.2).");
        prm.declare_entry("Maximum linear iterations",
                          "5",
                          Patterns::Integer(1),
                          "Krylov vectors of GMRES per Newton iteration; an "
                          "unconverged linear solve still gives the Newton "
                          "update (Section 8.2).");
        prm.declare_entry("Forcing term method",
                          "constant",
                          Patterns::Selection("constant|Eisenstat-Walker"),
                          "constant: the linear solve stops at ||J dv + F|| "
                          "<= eta ||F|| with eta = gamma, Eqs. (103)-(104); "
                          "Eisenstat-Walker: eta_k = 0.9 (||F_k|| / "
                          "||F_k-1||)^2 clipped to [1e-6, 0.1], starting at "
                          "gamma. Either way eta is at least tol F_scale / "
                          "(2 ||F||) (see Forcing term).");
        prm.declare_entry(
          "Line search",
          "full step",
          Patterns::Selection("full step|backtrack|polynomial"),
          "How far each Newton iterate moves along the update dv: full step = "
          "the whole dv (the paper's); backtrack = dv halved until ||F|| "
          "decreases; polynomial = the minimum of a quadratic, then cubic, "
          "model of ||F||^2 along dv, shortened until ||F||^2 falls by a "
          "fraction of its predicted decrease (Armijo-Goldstein). Each trial "
          "step costs a residual evaluation; the line searches help where "
          "||F|| stalls on kinks of the residual (yield, contact), with "
          "enough GMRES iterations for a good dv.");
        prm.declare_entry("Forcing term",
                          "1e-3",
                          Patterns::Double(),
                          "gamma in Eq. (103) (-), 0 < gamma < 1. GMRES "
                          "stops at ||J dv + F|| <= eta ||F|| with eta = "
                          "max(gamma, tol F_scale / (2 ||F||)): the last "
                          "Newton iteration solves only for what takes ||F|| "
                          "below the Newton tolerance (Kelley's safeguard "
                          "against oversolving).");
        prm.declare_entry("Perturbation",
                          "1e-3",
                          Patterns::Double(),
                          "b in the finite-difference step of J r, Eqs. "
                          "(101)-(102): eps r has the size b (mean |v| + "
                          "V_char) (-), > 0.");
        prm.declare_entry(
          "Krylov operator",
          "matrix-free",
          Patterns::Selection("matrix-free|probed Jacobian"),
          "The product J r of GMRES in the Newton equations (97): "
          "matrix-free = the finite difference (101) of the Newton residual "
          "about the iterate, one residual evaluation per GMRES iteration "
          "(the paper's Jacobian-free Newton-Krylov); probed Jacobian = the "
          "sparse product with the Jacobian the preconditioner is built on "
          "(Preconditioner = algebraic multigrid, geometric multigrid, "
          "direct or incomplete LU; with Preconditioner coupling = per grain "
          "the Jacobian of the simplified residual (114), which ignores "
          "contact between grains). That matrix is as old as the "
          "preconditioner (Preconditioner rebuild interval), so Newton "
          "converges linearly instead of quadratically, to the same "
          "Tolerance; it pays where the Jacobian changes little between "
          "rebuilds (one grain, smooth loading). A Newton iteration that "
          "reduces ||F|| by less than Probed Jacobian contraction switches "
          "the rest of that solve to matrix-free and the next step probes "
          "again.");
        prm.declare_entry(
          "Probed Jacobian contraction",
          "0.5",
          Patterns::Double(0),
          "With Krylov operator = probed Jacobian: the largest ||F_k+1|| / "
          "||F_k|| of a Newton iteration before the solve goes on "
          "matrix-free (-), 0 < c < 1.");
        prm.declare_entry("Preconditioner",
                          "weighted Jacobi",
                          Patterns::Selection("none|weighted Jacobi|"
                                              "multilevel|"
                                              "algebraic multigrid|geometric "
                                              "multigrid|direct|incomplete LU"),
                          "Right preconditioner of GMRES, Eq. (107), of the "
                          "residual chosen by Preconditioner coupling: none; "
                          "weighted Jacobi sweeps (112) on that residual "
                          "with the diagonal found by probing "
                          "(115); or multilevel: the paper's matrix-free "
                          "V-cycle (Section 7.2), weighted Jacobi sweeps on "
                          "the fine level and on coarse levels of twice the "
                          "spacing each, built from coarse particles (one "
                          "per occupied cell of the level below and grain, "
                          "summed mass and volume, centre-of-mass position, "
                          "volume-weighted stress) with the grains' elastic "
                          "tangent and no walls or contact, mass-weighted "
                          "restriction and bilinear prolongation (nodes held "
                          "by walls are not corrected); or algebraic "
                          "multigrid: one smoothed-"
                          "aggregation V-cycle (Trilinos ML) on its Jacobian, "
                          "assembled by the same "
                          "probes; or geometric multigrid: one V-cycle on "
                          "that Jacobian with coarse levels of twice the "
                          "spacing, bilinear prolongation P, coarse "
                          "operators P^T A P, Chebyshev smoothing (degree 2) "
                          "before and after each coarse correction and a "
                          "direct solve on the coarsest level; nodes held by "
                          "walls are solved first. The two multigrids need "
                          "the same probes as weighted Jacobi, and "
                          "converge GMRES in a few iterations at any grid "
                          "size and step; weighted Jacobi is cheaper to "
                          "build on small grids and short steps. Or direct: "
                          "the sparse LU factorization (Amesos KLU) of the "
                          "Jacobian the multigrids assemble, an exact "
                          "inverse on the probed branch; its cost grows "
                          "faster than the unknowns (fill-in) and the matrix "
                          "is factorized on one rank, so it suits 2D scenes "
                          "of up to about 1e5 unknowns. Or incomplete LU: "
                          "ILU(k) (Trilinos Ifpack) of the same Jacobian, "
                          "k = Incomplete LU fill level; its factors have "
                          "about as many entries as the Jacobian, so it "
                          "costs a fraction of direct where the contact "
                          "operator is recomposed often, for a few more "
                          "GMRES iterations; on several ranks each rank "
                          "factors its own rows. Without a "
                          "preconditioner, GMRES barely "
                          "reduces the rows of nodes with tiny mass at grain "
                          "edges.");
        prm.declare_entry(
          "Preconditioner coupling",
          "per grain",
          Patterns::Selection("per grain|contact|contact by iterate"),
          "The operator every preconditioner approximates: per grain, the "
          "simplified residual (114), which corrects each grain on its own "
          "with the centre-of-mass velocities of the Newton iterate frozen "
          "(the paper's; a bonded or touching neighbour then acts on a grain "
          "like a wall moving at that velocity); or contact, the Newton "
          "residual linearized on its contact branch, in which grains that "
          "share a node stay coupled there, so that a stiff grain bonded to "
          "a soft one is one body to the preconditioner. Contact probes each "
          "colour class of grains (grains sharing a node get different "
          "classes) separately: 9 dim residual evaluations in 2D (27 dim in "
          "3D) times the number of classes, about 2 for two bodies and up to "
          "7 for a 2D packing. Contact by iterate (geometric or algebraic "
          "multigrid, direct or incomplete LU only) is the same operator at "
          "every Newton iterate: the "
          "grains' Jacobian without contact and walls is probed as per grain "
          "(9 dim evaluations in 2D, once per Preconditioner rebuild "
          "interval), and in every Newton iteration it is composed with the "
          "Jacobian of the contact and wall corrections on that iterate's "
          "branch (node by node, for the cost of one transfer), so that a "
          "contact that closes or opens between iterates does not leave the "
          "preconditioner on the wrong branch, as it does in granular "
          "packings under load.");
        prm.declare_entry("Jacobi sweeps",
                          "2",
                          Patterns::Integer(1),
                          "Weighted Jacobi sweeps per preconditioner "
                          "application (Section 7.1).");
        prm.declare_entry("Jacobi weight",
                          "0.67",
                          Patterns::Double(),
                          "w in Eq. (112) (-), 0 < w <= 1. Sweeps converge "
                          "only for w < 2 / lambda_max(D^-1 J): where the "
                          "stiffness dominates the mass (large steps), "
                          "lambda_max is about 2.4 in 2D but 3.1 in 3D, so "
                          "the paper's 0.67 diverges in 3D there (use about "
                          "0.55). The multilevel V-cycle's coarse levels cap "
                          "it at 1.8 / lambda_max themselves.");
        prm.declare_entry(
          "Multilevel post-smoothing",
          "false",
          Patterns::Bool(),
          "Whether the multilevel V-cycle repeats its Jacobi sweeps on each "
          "level after adding the coarse correction (a standard V-cycle). "
          "false: the paper's defect-correction V-cycle (Section 7.2), which "
          "smooths only on the way down. true costs Jacobi sweeps more "
          "residual evaluations per application and takes fewer GMRES "
          "iterations.");
        prm.declare_entry("Multigrid levels",
                          "10",
                          Patterns::Integer(1),
                          "Most levels of the geometric multigrid (>= 2) or "
                          "of the multilevel V-cycle (1 = weighted Jacobi), "
                          "the grid of the run included. Coarsening also "
                          "stops where a level would have fewer than one "
                          "cell along a direction or a periodic direction "
                          "has an odd number of cells, and for the "
                          "geometric multigrid when the coarsest level has "
                          "at most 500 unknowns.");
        prm.declare_entry(
          "Multigrid smoother",
          "Chebyshev",
          Patterns::Selection("Chebyshev|incomplete LU"),
          "Smoother of Preconditioner = geometric multigrid on every level "
          "but the coarsest: Chebyshev, degree 2 on [lambda_max / 7, 1.1 "
          "lambda_max] of D^-1 A (lambda_max by power iteration), the same "
          "V-cycle on any number of ranks; or incomplete LU, one ILU(k) "
          "application of the level's operator (k = Incomplete LU fill "
          "level) before and after the coarse correction, a stronger "
          "smoother for about the same cost, but each rank factors its own "
          "rows, so the V-cycle depends on the partition.");
        prm.declare_entry("Incomplete LU fill level",
                          "0",
                          Patterns::Integer(0),
                          "k of ILU(k) for Preconditioner = incomplete LU: "
                          "the factors keep the entries within k levels of "
                          "fill of the Jacobian's graph (0: its own "
                          "pattern); larger k gives fewer GMRES iterations "
                          "for a costlier factorization, and at the "
                          "bandwidth of the graph (in nodes) the exact LU.");
        prm.declare_entry("Preconditioner rebuild interval",
                          "1",
                          Patterns::Integer(1),
                          "Time steps between probings of the "
                          "preconditioner: the weighted Jacobi diagonal "
                          "(115) or the multigrid's Jacobian, 9 dim "
                          "residual evaluations in 2D, 27 dim in 3D. In "
                          "between, the last one is reused while dt stays "
                          "within 10 % and the unknowns stay the same (see "
                          "Preconditioner on footprint change). 1 "
                          "probes in every step; reuse saves residual "
                          "evaluations where contacts change slowly, but a "
                          "stale preconditioner slows GMRES at impacts.");
        prm.declare_entry("Preconditioner rebuild threshold",
                          "0",
                          Patterns::Double(0),
                          "GMRES iterations per Newton iteration (-) above "
                          "which a step's preconditioner is probed again "
                          "for the next step, before the rebuild interval "
                          "is over; 0 rebuilds by the interval alone. With "
                          "a threshold a long interval costs little: the "
                          "preconditioner is kept while it works and "
                          "rebuilt when contacts or deformation have made "
                          "it stale.");
        prm.declare_entry(
          "Preconditioner on footprint change",
          "rebuild",
          Patterns::Selection("rebuild|carry over"),
          "What the preconditioner becomes when a node enters or leaves a "
          "grain's footprint, which changes the unknowns: rebuild, probed "
          "anew in that step; or carry over, kept for the unknowns that "
          "remain, with a new unknown scaled by its lumped mass, until the "
          "rebuild interval, the rebuild threshold or a change of dt by "
          "10 % rebuilds it. A moving grain changes its footprint every few "
          "steps (every 5 on the rebounding grain of Table I), so carry "
          "over saves most probings of an assembled preconditioner there, "
          "for a few more GMRES iterations; with a rebuild threshold the "
          "preconditioner is rebuilt once it has become stale. Not with "
          "Krylov operator = probed Jacobian, Preconditioner coupling = "
          "contact by iterate or the multilevel V-cycle's coarse levels, "
          "whose operators belong to the unknowns of the build.");
        prm.declare_entry(
          "Preconditioner refresh threshold",
          "0",
          Patterns::Integer(0),
          "With 'Preconditioner coupling = contact by iterate' only: GMRES "
          "iterations (-) up to which the Jacobian composed at a Newton "
          "iterate, with its factorization or multigrid hierarchy, is kept "
          "for the next iterate, of this step or the next; after a solve "
          "that took more, or a probing, it is composed anew. 0 composes "
          "at every iterate. Composing and factorizing cost tens of "
          "residual evaluations where the contact rows are many, so a "
          "threshold of 5 to 10 trades a few more GMRES iterations for "
          "fewer compositions (the preconditioner_compositions column of "
          "statistics.csv); Newton converges to the same tolerance.");
        prm.declare_entry("Maximum time step factor",
                          "2.5",
                          Patterns::Double(),
                          "k in dt <= k dt_exp, with dt_exp = alpha dx / s "
                          "of Eq. (122) (-), > 0; the strain-increment "
                          "limit (119) applies as well.");
        prm.declare_entry("Maximum halvings",
                          "5",
                          Patterns::Integer(0),
                          "Times dt may be halved within one step when "
                          "Newton does not converge; the run stops with a "
                          "message (output kept) after that.");
      }
      prm.leave_subsection();
    }


    void
    ImplicitSolver::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Implicit solver");
      {
        const auto check = [&prm](const bool         condition,
                                  const std::string &entry,
                                  const std::string &requirement) {
          require(condition,
                  "Implicit solver/" + entry,
                  prm.get(entry),
                  requirement);
        };
        theta = prm.get_double("Theta");
        check(theta >= 0.5 && theta <= 1,
              "Theta",
              "must satisfy 1/2 <= theta <= 1.");
        tolerance = prm.get_double("Tolerance");
        check(tolerance > 0, "Tolerance", "must be > 0.");
        characteristic_velocity = prm.get_double("Characteristic velocity");
        check(characteristic_velocity > 0,
              "Characteristic velocity",
              "must be > 0 m/s.");
        max_newton_iterations = prm.get_integer("Maximum Newton iterations");
        max_linear_iterations = prm.get_integer("Maximum linear iterations");
        forcing_term_method   = prm.get("Forcing term method") == "constant" ?
                                  ForcingTerm::constant :
                                  ForcingTerm::eisenstat_walker;
        const std::map<std::string, LineSearch> line_searches{
          {"full step", LineSearch::full_step},
          {"backtrack", LineSearch::backtrack},
          {"polynomial", LineSearch::polynomial}};
        line_search  = line_searches.at(prm.get("Line search"));
        forcing_term = prm.get_double("Forcing term");
        check(forcing_term > 0 && forcing_term < 1,
              "Forcing term",
              "must satisfy 0 < gamma < 1.");
        perturbation = prm.get_double("Perturbation");
        check(perturbation > 0, "Perturbation", "must be > 0.");
        krylov_operator = prm.get("Krylov operator") == "matrix-free" ?
                            KrylovOperator::matrix_free :
                            KrylovOperator::probed_jacobian;
        probed_jacobian_contraction =
          prm.get_double("Probed Jacobian contraction");
        check(probed_jacobian_contraction > 0 &&
                probed_jacobian_contraction < 1,
              "Probed Jacobian contraction",
              "must satisfy 0 < c < 1.");
        const std::string preconditioner_name = prm.get("Preconditioner");
        const std::map<std::string, Preconditioner> preconditioners{
          {"none", Preconditioner::none},
          {"weighted Jacobi", Preconditioner::weighted_jacobi},
          {"multilevel", Preconditioner::multilevel},
          {"algebraic multigrid", Preconditioner::algebraic_multigrid},
          {"geometric multigrid", Preconditioner::geometric_multigrid},
          {"direct", Preconditioner::direct},
          {"incomplete LU", Preconditioner::incomplete_lu}};
        preconditioner = preconditioners.at(preconditioner_name);
        const std::map<std::string, PreconditionerCoupling> couplings{
          {"per grain", PreconditionerCoupling::per_grain},
          {"contact", PreconditionerCoupling::contact},
          {"contact by iterate", PreconditionerCoupling::contact_by_iterate}};
        preconditioner_coupling =
          couplings.at(prm.get("Preconditioner coupling"));
        // The preconditioners that assemble the Jacobian (ProbedJacobian).
        const bool assembles_jacobian =
          preconditioner == Preconditioner::geometric_multigrid ||
          preconditioner == Preconditioner::algebraic_multigrid ||
          preconditioner == Preconditioner::direct ||
          preconditioner == Preconditioner::incomplete_lu;
        const std::string assembling =
          " needs Preconditioner = geometric multigrid, algebraic multigrid, "
          "direct or incomplete LU (the preconditioners that assemble the "
          "Jacobian).";
        check(preconditioner_coupling !=
                  PreconditionerCoupling::contact_by_iterate ||
                assembles_jacobian,
              "Preconditioner coupling",
              "contact by iterate" + assembling);
        check(krylov_operator != KrylovOperator::probed_jacobian ||
                assembles_jacobian,
              "Krylov operator",
              "probed Jacobian" + assembling);
        multigrid_levels = prm.get_integer("Multigrid levels");
        check(multigrid_levels >= 2 ||
                preconditioner != Preconditioner::geometric_multigrid,
              "Multigrid levels",
              "must be >= 2 for the geometric multigrid.");
        incomplete_lu_fill_level = prm.get_integer("Incomplete LU fill level");
        multigrid_smoother = prm.get("Multigrid smoother") == "Chebyshev" ?
                               MultigridSmoother::chebyshev :
                               MultigridSmoother::incomplete_lu;
        jacobi_sweeps      = prm.get_integer("Jacobi sweeps");
        jacobi_weight      = prm.get_double("Jacobi weight");
        multilevel_post_smoothing = prm.get_bool("Multilevel post-smoothing");
        check(jacobi_weight > 0 && jacobi_weight <= 1,
              "Jacobi weight",
              "must satisfy 0 < w <= 1.");
        rebuild_interval  = prm.get_integer("Preconditioner rebuild interval");
        rebuild_threshold = prm.get_double("Preconditioner rebuild threshold");
        refresh_threshold = prm.get_integer("Preconditioner refresh threshold");
        footprint_change =
          prm.get("Preconditioner on footprint change") == "rebuild" ?
            FootprintChange::rebuild :
            FootprintChange::carry_over;
        const std::string kept_for_build = "carry over cannot be used with ";
        check(footprint_change == FootprintChange::rebuild ||
                krylov_operator == KrylovOperator::matrix_free,
              "Preconditioner on footprint change",
              kept_for_build + "Krylov operator = probed Jacobian, which "
                               "multiplies by the Jacobian of the build.");
        check(footprint_change == FootprintChange::rebuild ||
                preconditioner_coupling !=
                  PreconditionerCoupling::contact_by_iterate,
              "Preconditioner on footprint change",
              kept_for_build + "Preconditioner coupling = contact by "
                               "iterate, which composes the Jacobian of the "
                               "build with the contact of the iterate.");
        check(footprint_change == FootprintChange::rebuild ||
                preconditioner != Preconditioner::multilevel ||
                multigrid_levels == 1,
              "Preconditioner on footprint change",
              kept_for_build + "the coarse levels of Preconditioner = "
                               "multilevel (Multigrid levels > 1), whose "
                               "coarse particles belong to the build.");
        max_time_step_factor = prm.get_double("Maximum time step factor");
        check(max_time_step_factor > 0,
              "Maximum time step factor",
              "must be > 0.");
        max_halvings           = prm.get_integer("Maximum halvings");
        energy_bound_tolerance = prm.get_double("Energy bound tolerance");
      }
      prm.leave_subsection();
    }
  } // namespace parameters
} // namespace gmpm
