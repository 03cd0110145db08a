#include <gmpm/contact/prescribed_motion.h>
#include <gmpm/parameters/pattern_tools.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gmpm
{
  std::string
  non_finite_velocity(const std::string &parameter,
                      const unsigned int component,
                      const double       t,
                      const double       value)
  {
    std::ostringstream message;
    message << "'" << parameter << "' gives velocity component "
            << component + 1 << " = " << value << " at t = " << t
            << " s: a velocity must be finite at every time of the run.";
    return message.str();
  }


  template <int dim>
  PrescribedMotion<dim>::PrescribedMotion(const parameters::Grains<dim> &grains)
    : functions(grains.grains.size())
    , parameter_names(grains.grains.size())
    , velocities(grains.grains.size())
    , attached_side(grains.grains.size(), 2 * dim)
  {
    for (unsigned int g = 0; g < grains.grains.size(); ++g)
      if (!grains.grains[g].prescribed_velocity.empty())
        {
          functions[g] = std::make_unique<FunctionParser<1>>(dim);
          functions[g]->initialize("t",
                                   grains.grains[g].prescribed_velocity,
                                   parameters::function_constants());
          parameter_names[g] =
            "Grains/Grain " + std::to_string(g + 1) + "/Prescribed velocity";
        }
    set_time(0);
  }


  template <int dim>
  unsigned int
  PrescribedMotion<dim>::attach_to_walls(
    const std::vector<std::unique_ptr<GrainField<dim>>> &grains,
    const parameters::Boundary<dim>                     &boundary)
  {
    if (grains.empty())
      return 0;
    // Per grain, the lowest attached side it has mass on (2 dim: none).
    std::vector<unsigned int> side_of(grains.size(), 2 * dim);
    for (unsigned int g = 0; g < grains.size(); ++g)
      for (const auto &wall : grains[g]->wall_dofs())
        if (boundary.sides[wall.side] ==
              parameters::BoundaryType::attached_wall &&
            grains[g]->mass().local_element(wall.dof) > 0)
          side_of[g] = std::min(side_of[g], wall.side);
    const MPI_Comm comm =
      grains[0]->mass().get_partitioner()->get_mpi_communicator();
    Utilities::MPI::min(side_of, comm, side_of);
    // A grain with a velocity of its own stays driven by it.
    for (unsigned int g = 0; g < grains.size(); ++g)
      if (functions[g])
        side_of[g] = 2 * dim;
    attach(side_of, boundary);
    return grains.size() - std::count(side_of.begin(), side_of.end(), 2 * dim);
  }


  template <int dim>
  void
  PrescribedMotion<dim>::attach(const std::vector<unsigned int> &sides,
                                const parameters::Boundary<dim> &boundary)
  {
    AssertDimension(sides.size(), functions.size());
    for (unsigned int g = 0; g < sides.size(); ++g)
      if (sides[g] < 2 * dim)
        {
          functions[g] = std::make_unique<FunctionParser<1>>(dim);
          functions[g]->initialize("t",
                                   boundary.wall_velocity[sides[g]],
                                   parameters::function_constants());
          parameter_names[g] = "Boundary/" +
                               parameters::Boundary<dim>::side_name(sides[g]) +
                               " wall velocity";
          attached_side[g] = sides[g];
        }
    set_time(time);
  }


  template <int dim>
  const std::vector<unsigned int> &
  PrescribedMotion<dim>::attached_sides() const
  {
    return attached_side;
  }


  template <int dim>
  double
  PrescribedMotion<dim>::current_time() const
  {
    return time;
  }


  template <int dim>
  bool
  PrescribedMotion<dim>::is_driven(const unsigned int grain) const
  {
    return functions[grain] != nullptr;
  }


  template <int dim>
  void
  PrescribedMotion<dim>::set_time(const double t)
  {
    time = t;
    for (unsigned int g = 0; g < functions.size(); ++g)
      if (functions[g])
        for (unsigned int d = 0; d < dim; ++d)
          {
            velocities[g][d] = functions[g]->value(Point<1>(t), d);
            AssertThrow(std::isfinite(velocities[g][d]),
                        ExcMessage(non_finite_velocity(
                          parameter_names[g], d, t, velocities[g][d])));
          }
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


  template <int dim>
  void
  PrescribedMotion<dim>::impose_velocity(
    const unsigned int                          grain,
    const GrainField<dim>                      &field,
    LinearAlgebra::distributed::Vector<double> &velocity) const
  {
    const auto &m = field.mass();
    for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
      velocity.local_element(i) =
        m.local_element(i) > 0 ? velocities[grain][i % dim] : 0.;
  }


  template class PrescribedMotion<2>;
  template class PrescribedMotion<3>;
} // namespace gmpm
