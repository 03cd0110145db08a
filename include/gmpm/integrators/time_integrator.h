#ifndef gmpm_integrators_time_integrator_h
#define gmpm_integrators_time_integrator_h

#include <gmpm/contact/contact_ledger.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/solvers/newton_krylov.h>

#include <memory>
#include <string>
#include <vector>

namespace gmpm
{
  /** What one time step did. Energies are this rank's share. */
  struct StepReport
  {
    /** The time step taken (s): the one asked for, or a halving of it. */
    double        dt = 0;
    ContactLedger grain_contact;
    ContactLedger walls;
    /**
     * (theta - 1/2) [sum_i m_i |v_i^1 - v_i^0|^2 + sum_p V_p (sigma^1 -
     * sigma^0) : (e^1 - e^0)], the theta term of Eq. (85) (J; J/m in 2D);
     * zero for the explicit scheme.
     */
    double theta_dissipation = 0;
    /** -L, the lumped-mass decrement of Eq. (84), >= 0 (J; J/m). */
    double lumped_mass_dissipation = 0;
    /** -P, the plastic work of Eq. (83) (J; J/m). */
    double plastic_dissipation = 0;
    /** Work removed by the artificial damping (Time integration/Damping),
     *  >= 0 (J; J/m). */
    double damping_dissipation = 0;
    /** Work of gravity on the grains that are not driven, g . sum_p m_p
     *  (x_p^1 - x_p^0) (J; J/m). */
    double gravity_work = 0;
    /** Work of the drivers: the grid kinetic energy change of the driven
     *  grains (J; J/m). */
    double driven_grain_work = 0;
    /**
     * Explicit scheme: the energy its staggered update loses in the step,
     * the change of the grid kinetic energy that the work of the forces
     * does not account for, -(Delta K - W_c + Delta s + P + D - G): Delta K
     * of the grains that are not driven, W_c the work of their contact,
     * bond and wall corrections (with the corrected velocities, Eq. (79)),
     * Delta s the strain energy change, P, D the plastic and damping
     * dissipation, G the work of gravity on the points' displacement.
     * Negative when the scheme gains energy; zero for the theta scheme
     * (J; J/m).
     */
    double leapfrog_dissipation = 0;
    /** Newton-Krylov totals over all attempts (implicit only). */
    solvers::SolveReport solver;
    /** An attempt whose failure halved dt (Section 8.2). */
    struct FailedAttempt
    {
      /** The attempt's time step (s). */
      double dt;
      /** Why Newton failed. */
      std::string reason;
    };
    /** The attempts of this step that failed, in order: one per halving. */
    std::vector<FailedAttempt> failed_attempts;
  };


  /**
   * A time step from grid fields already transferred from the particles
   * (Section 3.3): it ends with the points moved and their velocities,
   * stresses and volumes updated.
   */
  template <int dim>
  class TimeIntegrator
  {
  public:
    using Grains = std::vector<std::unique_ptr<GrainField<dim>>>;

    virtual ~TimeIntegrator() = default;

    /**
     * Forget what a step reuses from earlier steps (the implicit scheme's
     * preconditioner), so that the next step depends on the particle state
     * alone: done at every checkpoint, so that a resumed run repeats the
     * steps of the uninterrupted one bit for bit.
     */
    virtual void
    discard_reused_state()
    {}

    /** Advance from @p time by @p dt, or by less if it must halve. */
    virtual StepReport
    step(const double time, const double dt, Grains &grains) = 0;
  };
} // namespace gmpm

#endif
