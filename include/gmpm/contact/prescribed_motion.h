#ifndef gmpm_contact_prescribed_motion_h
#define gmpm_contact_prescribed_motion_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/parameters/boundary.h>
#include <gmpm/parameters/grains.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace gmpm
{
  /**
   * The message for a velocity function (parameter @p parameter) whose
   * component @p component is the non-finite @p value at time @p t.
   */
  std::string
  non_finite_velocity(const std::string &parameter,
                      const unsigned int component,
                      const double       t,
                      const double       value);


  /**
   * Grains that are rigid bodies with a prescribed velocity v(t): pistons
   * (Grains/Grain N/Prescribed velocity) and grains attached to a wall,
   * which the wall carries with its velocity (Section 8.5: grains attached
   * to the moving boundary of the shear cell). Other grains meet them
   * through the contact algorithm, with the prescribed velocity in place of
   * the centre-of-mass velocity where a driven grain has mass (Section 2:
   * imposed boundary conditions enter "through the contact force by
   * specifying v").
   */
  template <int dim>
  class PrescribedMotion
  {
  public:
    explicit PrescribedMotion(const parameters::Grains<dim> &grains);

    /**
     * Attach to its wall every grain that has mass on the nodes of an
     * 'attached wall' side (after a particle-to-grid transfer at t = 0):
     * it is then driven with that wall's velocity. Returns the number of
     * grains attached. Collective.
     */
    unsigned int
    attach_to_walls(const std::vector<std::unique_ptr<GrainField<dim>>> &grains,
                    const parameters::Boundary<dim> &boundary);

    /** The side each grain is attached to (2 dim: none). */
    const std::vector<unsigned int> &
    attached_sides() const;

    /** Attach grain g to side @p sides[g] where it is < 2 dim (resuming
     *  from a checkpoint; attach_to_walls() at t = 0 decides them). */
    void
    attach(const std::vector<unsigned int> &sides,
           const parameters::Boundary<dim> &boundary);

    /** The time of the last set_time() (s). */
    double
    current_time() const;

    bool
    is_driven(const unsigned int grain) const;

    /** Evaluate the prescribed velocities at time @p time (s). */
    void
    set_time(const double time);

    /** v(t) of a driven grain at the time of the last set_time(). */
    const Tensor<1, dim> &
    velocity(const unsigned int grain) const;

    /** Set the owned entries of @p momentum of driven @p grain to m v(t). */
    void
    impose(const unsigned int                          grain,
           const GrainField<dim>                      &field,
           LinearAlgebra::distributed::Vector<double> &momentum) const;

    /** Set the owned entries of @p velocity of driven @p grain to v(t)
     *  where it has mass, and to zero elsewhere. */
    void
    impose_velocity(const unsigned int                          grain,
                    const GrainField<dim>                      &field,
                    LinearAlgebra::distributed::Vector<double> &velocity) const;

  private:
    /** Time of the last set_time(). */
    double                                          time = 0;
    std::vector<std::unique_ptr<FunctionParser<1>>> functions;
    /** The parameter each function comes from, for messages. */
    std::vector<std::string>    parameter_names;
    std::vector<Tensor<1, dim>> velocities;
    std::vector<unsigned int>   attached_side;
  };
} // namespace gmpm

#endif
