#ifndef gmpm_contact_walls_h
#define gmpm_contact_walls_h

#include <gmpm/contact/contact_decisions.h>
#include <gmpm/contact/contact_ledger.h>
#include <gmpm/fields/grain_field.h>
#include <gmpm/parameters/boundary.h>

#include <deal.II/base/function_parser.h>

#include <array>
#include <memory>

namespace gmpm
{
  /**
   * Rigid walls on the sides of the domain, treated as the contact of a
   * grain with a body of prescribed velocity (Section 2: "imposed strain
   * boundary conditions are imposed through the contact force by specifying
   * v on the boundary"). At a wall node the grain's outward normal is the
   * wall's outward normal n; the grain approaches the wall when
   * n . (v_g - v_wall) > 0, Eq. (49), and the correction (51) removes that
   * normal component; Coulomb friction with the wall removes tangential slip
   * up to mu times the normal correction, Eqs. (52)-(54). A grain leaving
   * the wall is untouched.
   *
   * The correction acts on the nodal momentum m_gi v_gi, never dividing by
   * the nodal mass, so nodes of tiny mass at grain edges are harmless.
   *
   * A clamped side is a no-slip wall: every grain node on it takes the
   * wall's velocity, approaching or leaving, and the correction's work goes
   * to the normal work of the ledger. An attached wall acts like a wall
   * here; the grains touching it at the
   * start are carried by it (PrescribedMotion). Wall velocities are
   * functions of time.
   */
  template <int dim>
  class Walls
  {
  public:
    explicit Walls(const parameters::Boundary<dim> &boundary);

    /** Evaluate the wall velocities at time @p time (s). */
    void
    set_time(const double time);

    /** The time of the last set_time() (s). */
    double
    current_time() const;

    /** Largest wall speed |v_wall| (m/s) at the time of set_time(), over
     *  the sides that are walls; 0 without walls. */
    double
    max_speed() const;

    /**
     * Apply Eqs. (49)-(54) to the trial momentum @p momentum of @p grain,
     * grain number @p grain_index (locally owned wall DoFs). The ledger
     * counts the wall nodes corrected, the work of the friction and the
     * grain's impulse. With @p decisions the approach and slip decisions
     * are recorded or replayed.
     */
    ContactLedger
    apply(const unsigned int                          grain_index,
          const GrainField<dim>                      &grain,
          LinearAlgebra::distributed::Vector<double> &momentum,
          ContactDecisions *decisions = nullptr) const;

  private:
    const parameters::Boundary<dim>                        &boundary;
    std::array<std::unique_ptr<FunctionParser<1>>, 2 * dim> velocity_functions;
    std::array<Tensor<1, dim>, 2 * dim>                     velocity;
    double                                                  time = 0;
  };
} // namespace gmpm

#endif
