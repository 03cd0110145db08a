#ifndef gmpm_integrators_trial_momentum_h
#define gmpm_integrators_trial_momentum_h

#include <gmpm/contact/contact_decisions.h>
#include <gmpm/contact/grain_contact.h>
#include <gmpm/contact/prescribed_motion.h>
#include <gmpm/contact/walls.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/integrators/body_force.h>
#include <gmpm/integrators/step_context.h>
#include <gmpm/integrators/time_integrator.h>

#include <deal.II/base/tensor.h>
#include <deal.II/base/timer.h>

#include <memory>
#include <vector>

namespace gmpm
{
  /** Where the trial momentum of corrected_trial_momentum() starts. */
  enum class StartMomentum
  {
    /** m v^0 = momentum(), transferred from the points. */
    transferred,
    /** What new_momentum() holds on entry: the explicit step's v^0 with
     *  the contact and wall conditions imposed. */
    constrained
  };

  /**
   * The corrected trial momentum of both integrators, in momentum form (no
   * division by the nodal mass): each grain's new_momentum() becomes
   * m v~ = m v^0 + @p step (f_int + m g + f_d), Eq. (47) (step = dt) or Eq. (41)
   * to n + theta (step = theta dt), with f = 0; driven grains take m v(t);
   * m v^0 is as @p start says; f_d is the damping force of the context's
   * body force at the velocity new_velocity() (explicit: the constrained
   * v^0; implicit: the trial v^theta), whose work -step f_d . v goes to
   * damping_dissipation; then the contact between grains (if the scene has
   * it) and the walls correct it, Eqs. (49)-(55), with @p evaluation and
   * @p decisions passed to the contact and wall corrections. Owned entries
   * are corrected; ghosts of new_momentum() are up to date only before the
   * wall correction. The force() of each grain must hold f_int. The grain
   * contact of the evaluations final and start is timed in the section
   * "grain contact"; @p correction_time is the time the contact correction
   * stands for (GrainContact::apply()). Returns the ledgers.
   */
  template <int dim>
  StepReport
  corrected_trial_momentum(
    const StepContext<dim>                        &context,
    const double                                   step,
    const double                                   correction_time,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const typename GrainContact<dim>::Evaluation   evaluation,
    ContactDecisions                              *decisions = nullptr,
    const StartMomentum start = StartMomentum::transferred);

  /**
   * The first half of corrected_trial_momentum(): the trial momentum m v~
   * before the contact and wall corrections (ghosts up to date). Returns
   * the damping ledger.
   */
  template <int dim>
  StepReport
  uncorrected_trial_momentum(
    const StepContext<dim>                        &context,
    const double                                   step,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const StartMomentum start = StartMomentum::transferred);

  /**
   * The second half of corrected_trial_momentum(): the contact and wall
   * corrections of the trial momenta that new_momentum() holds (ghosts up
   * to date), with their ledgers added to @p report.
   */
  template <int dim>
  void
  correct_trial_momentum(
    const StepContext<dim>                        &context,
    const double                                   correction_time,
    std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const typename GrainContact<dim>::Evaluation   evaluation,
    ContactDecisions                              *decisions,
    StepReport                                    &report);

  /**
   * The work of gravity in a step, g . sum_g D_g over the grains that are
   * not driven, with D_g = @p mass_displacement[g] = sum_p m_p dx_p of the
   * grain's points (ParticleGridTransfer::TransferEnergy).
   */
  template <int dim>
  double
  gravity_work(const BodyForce<dim>              &body_force,
               const PrescribedMotion<dim>       &prescribed_motion,
               const std::vector<Tensor<1, dim>> &mass_displacement);

  /** The change of the grid kinetic energy in a step (J; J/m in 2D). */
  struct GridKineticEnergyChange
  {
    /** Of the driven grains: the work of their drivers. */
    double driven_grains = 0;
    /** Of the other grains. */
    double free_grains = 0;
  };

  /**
   * sum_i m_i (|v_i^1|^2 - |v_i^0|^2) / 2 with velocity() and
   * new_velocity() of each grain, summed separately over the driven and
   * the other grains (this rank's share). The work the drivers do on the
   * grains they push is in the contact ledger.
   */
  template <int dim>
  GridKineticEnergyChange
  grid_kinetic_energy_change(
    const PrescribedMotion<dim>                         &prescribed_motion,
    const std::vector<std::unique_ptr<GrainField<dim>>> &grains);
} // namespace gmpm

#endif
