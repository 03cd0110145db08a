#include <gmpm/contact/prescribed_motion.h>

namespace gmpm
{
  template <int dim>
  PrescribedMotion<dim>::PrescribedMotion(const parameters::Grains<dim> &grains)
    : functions(grains.grains.size())
    , velocities(grains.grains.size())
  {
    for (unsigned int g = 0; g < grains.grains.size(); ++g)
      if (!grains.grains[g].prescribed_velocity.empty())
        {
          functions[g] = std::make_unique<FunctionParser<1>>(dim);
          functions[g]->initialize("t",
                                   grains.grains[g].prescribed_velocity,
                                   {});
        }
    set_time(0);
  }


  template <int dim>
  bool
  PrescribedMotion<dim>::any() const
  {
    for (const auto &f : functions)
      if (f)
        return true;
    return false;
  }


  template <int dim>
  bool
  PrescribedMotion<dim>::is_driven(const unsigned int grain) const
  {
    return functions[grain] != nullptr;
  }


  template <int dim>
  void
  PrescribedMotion<dim>::set_time(const double time)
  {
    for (unsigned int g = 0; g < functions.size(); ++g)
      if (functions[g])
        for (unsigned int d = 0; d < dim; ++d)
          velocities[g][d] = functions[g]->value(Point<1>(time), d);
  }


  template <int dim>
  const Tensor<1, dim> &
  PrescribedMotion<dim>::velocity(const unsigned int grain) const
  {
    return velocities[grain];
  }


  template <int dim>
  void
  PrescribedMotion<dim>::impose(
    const unsigned int                          grain,
    const GrainField<dim>                      &field,
    LinearAlgebra::distributed::Vector<double> &momentum) const
  {
    const auto &m = field.mass();
    for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
      momentum.local_element(i) =
        m.local_element(i) * velocities[grain][i % dim];
  }


  template class PrescribedMotion<2>;
  template class PrescribedMotion<3>;
} // namespace gmpm
