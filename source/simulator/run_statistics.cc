#include <gmpm/simulator/run_statistics.h>

namespace gmpm
{
  Statistics
  run_statistics(const unsigned int dim, const bool stress_diagnostics)
  {
    const std::string energy = "J; J/m";
    Statistics        s;
    s.declare("step", "", "time step number n");
    s.declare("time", "s", "simulated time t^n");
    s.declare("dt", "s", "time step that led to this row; 0 in the first row");
    s.declare("particle_kinetic_energy",
              "J; J/m in 2D",
              "k = sum_p m_p v_p^2 / 2, Eq. (28)");
    s.declare("grid_kinetic_energy",
              energy,
              "K = sum_gi m_gi v_gi^2 / 2, lumped grid mass, K <= k");
    s.declare("strain_energy",
              energy,
              "s = sum_p V_p e_e,p : T : e_e,p / 2, Eq. (78), with the "
              "elastic strain e_e");
    s.declare("total_energy", energy, "E = k + s");
    s.declare("relative_energy_change",
              "-",
              "(E - E^0) / E_s, E_s = E^0, or the largest E so far when "
              "E^0 = 0");
    const char *axis[] = {"x", "y", "z"};
    for (unsigned int d = 0; d < dim; ++d)
      s.declare(std::string("momentum_") + axis[d],
                "kg m/s; kg/s in 2D",
                std::string("sum_p m_p v_p,") + axis[d]);
    s.declare("n_points", "", "number of material points");
    s.declare("wall_nodes",
              "",
              "grain nodes whose approach to a wall was removed in the step "
              "leading to this row, Eq. (51)");
    s.declare("contact_nodes",
              "",
              "grid nodes where a grain-grain contact correction acted in "
              "the step leading to this row, Eqs. (49)-(55)");
    s.declare("normal_contact_work",
              energy,
              "work of the normal contact and wall corrections so far, Eq. "
              "(79), with the corrected velocities; zero without volume "
              "weighting, unless moving walls or driven grains push");
    s.declare("friction_dissipation",
              energy,
              "energy dissipated by grain-grain and wall friction so far, "
              "minus Eq. (82), >= 0");
    s.declare("bond_work",
              energy,
              "work of the corrections holding bonded grains together so "
              "far");
    s.declare("bonded_pairs", "", "pairs of grains bonded now");
    s.declare("debonded_pairs", "", "pairs whose bond broke so far, Eq. (12)");
    s.declare("grain_dofs",
              "",
              "DoFs of all grains' velocity fields (footprints only)");
    s.declare("footprint_rebuilds",
              "",
              "footprint (DoF) rebuilds of all grains so far");
    s.declare("theta_dissipation",
              energy,
              "energy removed by the theta - 1/2 term of Eq. (85) so far, "
              ">= 0, on the grains that are not driven; zero for the "
              "explicit scheme");
    s.declare("lumped_mass_dissipation",
              energy,
              "energy removed by the lumped mass matrix so far, minus Eq. "
              "(84), >= 0");
    s.declare("dissipated_energy",
              energy,
              "theta_dissipation + lumped_mass_dissipation + "
              "friction_dissipation + plastic_dissipation + "
              "damping_dissipation + leapfrog_dissipation");
    s.declare("energy_balance",
              "-",
              "(E + dissipated_energy - normal_contact_work - bond_work - "
              "gravity_work - driven_grain_work - E^0) / E_s: zero if Eq. "
              "(85), the work of the corrections, of gravity and of the "
              "drivers account for every change of E; E_s as for "
              "relative_energy_change");
    s.declare("newton_iterations",
              "",
              "Newton iterations of the step leading to this row (all "
              "attempts)");
    s.declare("linear_iterations",
              "",
              "GMRES iterations of that step (all attempts)");
    s.declare("residual_evaluations",
              "",
              "evaluations of the residual (105) in that step, "
              "preconditioner included");
    s.declare("nonlinear_residual",
              "-",
              "||F||_2 / F_scale at the end of that step, Eq. (96)");
    s.declare("dt_halvings", "", "halvings of dt in that step (8.2)");
    s.declare("plastic_dissipation",
              energy,
              "energy dissipated by plastic flow so far, minus Eq. (83), "
              ">= 0");
    if (stress_diagnostics)
      {
        s.declare("mean_stress_difference",
                  "Pa",
                  "volume-weighted mean of the in-plane principal stress "
                  "difference sigma_1 - sigma_2 over all points");
        s.declare("max_stress_difference",
                  "Pa",
                  "largest sigma_1 - sigma_2 of any point");
        s.declare("fraction_above_threshold",
                  "-",
                  "fraction of the grain area with sigma_1 - sigma_2 above "
                  "'Stress diagnostics/Stress threshold'");
      }
    s.declare("damping_dissipation",
              energy,
              "energy removed by the artificial damping so far (Time "
              "integration/Damping), >= 0; included in dissipated_energy");
    s.declare("gravity_work",
              energy,
              "work of gravity on the grains that are not driven so far, "
              "g . sum_p m_p (x_p - x_p^0); in energy_balance");
    s.declare("leapfrog_dissipation",
              energy,
              "explicit scheme: energy lost by its staggered update so far, "
              "-(Delta K - W_c + Delta s + P + D - G) summed over the steps: "
              "Delta K the grid kinetic energy change of the grains not "
              "driven, W_c the work of their corrections, Delta s the "
              "strain energy change, P, D, G the plastic, damping and "
              "gravity terms; negative when the scheme gains energy; zero "
              "for the theta scheme; in dissipated_energy");
    s.declare("driven_grain_work",
              energy,
              "work of the drivers on the driven grains so far (the change "
              "of their grid kinetic energy); in energy_balance");
    s.declare("preconditioner_builds",
              "",
              "probings of the implicit preconditioner in the step leading "
              "to this row (all attempts; Implicit solver/Preconditioner "
              "rebuild interval)");
    s.declare("preconditioner_compositions",
              "",
              "Jacobians composed at Newton iterates in the step leading to "
              "this row, with 'Preconditioner coupling = contact by "
              "iterate' (Implicit solver/Preconditioner refresh threshold)");
    return s;
  }
} // namespace gmpm
