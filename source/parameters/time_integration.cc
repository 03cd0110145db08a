#include <gmpm/parameters/pattern_tools.h>
#include <gmpm/parameters/time_integration.h>

namespace gmpm
{
  namespace parameters
  {
    template <int dim>
    void
    TimeIntegration<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Time integration");
      {
        prm.declare_entry("Integrator",
                          "explicit",
                          Patterns::Selection("explicit|implicit"),
                          "Time integrator: explicit = the leapfrog scheme "
                          "of Eqs. (44)-(47); implicit = the theta scheme of "
                          "Eqs. (38)-(43) solved by Jacobian-free "
                          "Newton-Krylov (subsection 'Implicit solver').");
        prm.declare_entry(
          "Explicit stress velocity",
          "constrained",
          Patterns::Selection("constrained|transferred"),
          "The grid velocity v^0 whose gradient gives the explicit strain "
          "increment, Eq. (46): constrained = the velocity transferred from "
          "the points (36)-(37) with the contact, bond and wall corrections "
          "(49)-(55) imposed, as v^1 of the previous step satisfied them "
          "(bodies at rest on walls or bonded stay at rest); transferred "
          "= the transferred velocity as it is (the paper's Eq. (46) read "
          "literally: the corrections never enter the strain, so a box "
          "resting on a floor gains energy and jumps and bonded bodies "
          "blow up; it gains less energy in fast wall impacts).");
        prm.declare_entry("End time",
                          "1",
                          Patterns::Double(),
                          "Simulated time at which the run stops (s), > 0.");
        prm.declare_entry("Maximum number of steps",
                          "0",
                          Patterns::Integer(0),
                          "Stop after this many steps even if the end time "
                          "is not reached; 0 means no limit.");
        prm.declare_entry(
          "Maximum predicted steps",
          "1e7",
          Patterns::Double(0),
          "Before the run, the number of steps is predicted as End time "
          "over the time step at t = 0 (the CFL step alpha dx / s of Eq. "
          "(122), the point-speed and strain-increment limits, or 'Time "
          "step') and printed; a run predicted to need more than this many "
          "steps (and not stopped earlier by 'Maximum number of steps') is "
          "refused before anything is written (a wave speed or end time "
          "off by orders of magnitude). 0 means no check.");
        prm.declare_entry("Time step control",
                          "CFL",
                          Patterns::Selection("CFL|fixed"),
                          "CFL: dt = min(alpha dx / s, eps_max / (de/dt)_max) "
                          "each step, Eqs. (120)-(123), and for the implicit "
                          "integrator dt = min(k alpha dx / s, eps_max / "
                          "(de/dt)_max), Eq. (119) with k = 'Implicit "
                          "solver/Maximum time step factor'; fixed: dt = "
                          "'Time step'.");
        prm.declare_entry("CFL number",
                          "0.25",
                          Patterns::Double(),
                          "alpha in Eq. (122), dt = alpha dx / c with c "
                          "the fastest wave speed (121) of the grains' "
                          "materials (-), 0 < alpha <= 1; also "
                          "no point moves more than alpha cells in a step: "
                          "dt <= alpha dx / (max |v_p| + max |v_wall|).");
        prm.declare_entry("Maximum strain increment",
                          "0.01",
                          Patterns::Double(),
                          "Largest strain increment allowed in one step "
                          "(-), Eqs. (119) and (123); > 0.");
        prm.declare_entry("Time step",
                          "1e-3",
                          Patterns::Double(),
                          "Time step with fixed control (s), > 0.");
        prm.declare_entry("Gravity",
                          vector_text<dim>("0"),
                          vector_pattern<dim>(),
                          "Body force per unit mass (m/s^2).");
        prm.declare_entry(
          "Damping",
          "none",
          Patterns::Selection("none|viscous"),
          "Artificial damping of the grid velocities, for runs that should "
          "reach static equilibrium; it changes the dynamics and its work "
          "is booked as damping_dissipation. none; viscous = the nodal "
          "force -c m v (c = 'Damping coefficient', 1/s; critical for a "
          "mode of angular frequency omega at c = 2 omega).");
        prm.declare_entry("Damping coefficient",
                          "0",
                          Patterns::Double(0),
                          "c (1/s) of viscous damping, see 'Damping'.");
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    TimeIntegration<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Time integration");
      {
        integrator = prm.get("Integrator") == "explicit" ?
                       Integrator::explicit_leapfrog :
                       Integrator::implicit_theta;
        explicit_stress_velocity =
          prm.get("Explicit stress velocity") == "constrained" ?
            ExplicitStressVelocity::constrained :
            ExplicitStressVelocity::transferred;
        end_time = prm.get_double("End time");
        require(end_time > 0,
                "Time integration/End time",
                prm.get("End time"),
                "the end time must be > 0 s.");
        max_steps           = prm.get_integer("Maximum number of steps");
        max_predicted_steps = prm.get_double("Maximum predicted steps");
        time_step_control   = prm.get("Time step control") == "CFL" ?
                                TimeStepControl::cfl :
                                TimeStepControl::fixed;
        cfl_number          = prm.get_double("CFL number");
        require(cfl_number > 0 && cfl_number <= 1,
                "Time integration/CFL number",
                prm.get("CFL number"),
                "alpha must satisfy 0 < alpha <= 1.");
        max_strain_increment = prm.get_double("Maximum strain increment");
        require(max_strain_increment > 0,
                "Time integration/Maximum strain increment",
                prm.get("Maximum strain increment"),
                "must be > 0.");
        fixed_time_step = prm.get_double("Time step");
        require(fixed_time_step > 0,
                "Time integration/Time step",
                prm.get("Time step"),
                "the time step must be > 0 s.");
        gravity                = get_vector<dim>(prm, "Gravity");
        const std::string name = prm.get("Damping");
        damping = name == "viscous" ? Damping::viscous : Damping::none;
        damping_coefficient = prm.get_double("Damping coefficient");
      }
      prm.leave_subsection();
    }


    template struct TimeIntegration<2>;
    template struct TimeIntegration<3>;
  } // namespace parameters
} // namespace gmpm
