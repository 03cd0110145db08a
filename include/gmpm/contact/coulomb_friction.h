#ifndef gmpm_contact_coulomb_friction_h
#define gmpm_contact_coulomb_friction_h

#include <gmpm/contact/contact_decisions.h>

#include <deal.II/base/tensor.h>

namespace gmpm
{
  /**
   * Coulomb friction of a contact correction, Eqs. (52)-(54), for the grain
   * and the wall contact alike: @p q_t is the tangential part of the
   * relative momentum m_g (v~_g - v~) and @p slide_limit = mu |dp_n| the
   * most friction can remove, mu times the normal correction. The slip is
   * removed while it is within the limit (stick), otherwise the limit is
   * removed along it (slide): mu' = min(mu, slip / approach), never
   * reversing the slip. The stick or slide decision goes through
   * @p decisions.
   */
  template <int dim>
  Tensor<1, dim>
  coulomb_friction(const Tensor<1, dim> &q_t,
                   const double          slide_limit,
                   ContactDecisions     *decisions)
  {
    const double q_t_abs = q_t.norm();
    if (!decide(decisions, slide_limit < q_t_abs))
      return -q_t;
    if (q_t_abs > 0)
      return -slide_limit / q_t_abs * q_t;
    return Tensor<1, dim>();
  }
} // namespace gmpm

#endif
