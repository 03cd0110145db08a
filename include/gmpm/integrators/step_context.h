#ifndef gmpm_integrators_step_context_h
#define gmpm_integrators_step_context_h

#include <gmpm/contact/grain_contact.h>
#include <gmpm/contact/prescribed_motion.h>
#include <gmpm/contact/walls.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/integrators/body_force.h>
#include <gmpm/transfer/particle_grid_transfer.h>

#include <deal.II/base/timer.h>

namespace gmpm
{
  /**
   * What a time step works with besides the grains' fields: the
   * particle-grid transfer, the contact between grains, the walls and the
   * driven grains (whose time the step sets), the body forces, the grid and
   * the timer. The simulator makes one and hands it to the integrator,
   * which hands it to the residual of the implicit scheme.
   */
  template <int dim>
  struct StepContext
  {
    ParticleGridTransfer<dim> &transfer;
    /** Null when the scene has a single grain. */
    GrainContact<dim>         *contact;
    Walls<dim>                &walls;
    PrescribedMotion<dim>     &prescribed_motion;
    BodyForce<dim>             body_force;
    const BackgroundGrid<dim> &grid;
    /** The grain contact of a step's corrections is timed in its section
     *  "grain contact" (not that of the residual's trial evaluations). */
    TimerOutput &timer;

    /** Evaluate the wall and driver velocities at time @p t (s). */
    void
    set_time(const double t) const
    {
      walls.set_time(t);
      prescribed_motion.set_time(t);
    }
  };
} // namespace gmpm

#endif
