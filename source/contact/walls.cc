#include <gmpm/contact/coulomb_friction.h>
#include <gmpm/contact/prescribed_motion.h>
#include <gmpm/contact/walls.h>
#include <gmpm/parameters/pattern_tools.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  template <int dim>
  Walls<dim>::Walls(const parameters::Boundary<dim> &boundary)
    : boundary(boundary)
  {
    for (unsigned int side = 0; side < 2 * dim; ++side)
      {
        velocity_functions[side] = std::make_unique<FunctionParser<1>>(dim);
        velocity_functions[side]->initialize("t",
                                             boundary.wall_velocity[side],
                                             parameters::function_constants());
      }
    set_time(0);
  }


  template <int dim>
  void
  Walls<dim>::set_time(const double t)
  {
    time = t;
    for (unsigned int side = 0; side < 2 * dim; ++side)
      for (unsigned int d = 0; d < dim; ++d)
        {
          velocity[side][d] =
            velocity_functions[side]->value(Point<1>(time), d);
          AssertThrow(std::isfinite(velocity[side][d]),
                      ExcMessage(non_finite_velocity(
                        "Boundary/" +
                          parameters::Boundary<dim>::side_name(side) +
                          " wall velocity",
                        d,
                        time,
                        velocity[side][d])));
        }
  }


  template <int dim>
  double
  Walls<dim>::current_time() const
  {
    return time;
  }


  template <int dim>
  double
  Walls<dim>::max_speed() const
  {
    double speed = 0;
    for (unsigned int side = 0; side < 2 * dim; ++side)
      if (boundary.is_wall(side))
        speed = std::max(speed, velocity[side].norm());
    return speed;
  }


  template <int dim>
  ContactLedger
  Walls<dim>::apply(const unsigned int                          grain_index,
                    const GrainField<dim>                      &grain,
                    LinearAlgebra::distributed::Vector<double> &momentum,
                    ContactDecisions                           *decisions) const
  {
    ContactLedger ledger;
    const auto   &mass = grain.mass();
    for (const auto &wall : grain.wall_dofs())
      {
        // The node's DoFs are consecutive; the wall's normal is component
        // side / 2, outward: -e_d (lower side) or +e_d (upper side).
        const unsigned int normal_component = wall.side / 2;
        const unsigned int first            = wall.dof - normal_component;
        Tensor<1, dim>     n;
        n[normal_component] = (wall.side % 2 == 0) ? -1. : 1.;

        const double   m = mass.local_element(first);
        Tensor<1, dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = momentum.local_element(first + d);
        const Tensor<1, dim> q = p - m * velocity[wall.side]; // m (v_g - v_w)
        if (boundary.sides[wall.side] == parameters::BoundaryType::clamped)
          {
            if (m == 0) // a footprint node no point reaches
              continue;
            // No slip: the node takes the wall's velocity.
            const Tensor<1, dim> p_new = p - q;
            for (unsigned int d = 0; d < dim; ++d)
              {
                momentum.local_element(first + d) = p_new[d];
                ledger.add_impulse(grain_index * dim + d, -q[d]);
              }
            ++ledger.n_contact_nodes;
            ledger.normal_work -= (p_new * q) / m;
            continue;
          }
        const double q_n = n * q;
        if (boundary.wall_detection == parameters::ContactDetection::gap)
          {
            // Gap check: the grain's material at the node lies less than
            // half a cell inside the wall (its mirror image less than a
            // cell away).
            if (m == 0)
              continue;
            const double inside =
              -(grain.mass_offset().local_element(wall.dof) / m) *
              n[normal_component];
            if (!(inside < 0.5 * grain.cell_size()[normal_component]))
              continue;
          }
        if (!decide(decisions, q_n > 0)) // Eq. (49)
          continue;
        const double friction = boundary.wall_friction;

        const Tensor<1, dim> dp_normal = -q_n * n; // Eq. (51)
        const Tensor<1, dim> dp_friction =
          (friction > 0) ?
            coulomb_friction(q - q_n * n, friction * q_n, decisions) :
            Tensor<1, dim>();
        const Tensor<1, dim> p_new = p + dp_normal + dp_friction;
        for (unsigned int d = 0; d < dim; ++d)
          {
            momentum.local_element(first + d) = p_new[d];
            ledger.add_impulse(grain_index * dim + d,
                               dp_normal[d] + dp_friction[d]);
          }
        ++ledger.n_contact_nodes;
        ledger.normal_work += (p_new * dp_normal) / m;
        ledger.friction_work += (p_new * dp_friction) / m;
      }
    return ledger;
  }


  template class Walls<2>;
  template class Walls<3>;
} // namespace gmpm
