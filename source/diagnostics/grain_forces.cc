#include <gmpm/diagnostics/grain_forces.h>

#include <deal.II/base/mpi.h>

namespace gmpm
{
  template <int dim>
  GrainForces<dim>::GrainForces(const unsigned int n_grains, const double start)
    : n_grains(n_grains)
    , window_start(start)
    , impulse(2 * n_grains * dim, 0.)
  {}


  template <int dim>
  double
  GrainForces<dim>::start() const
  {
    return window_start;
  }


  template <int dim>
  void
  GrainForces<dim>::add(const GrainForces &other)
  {
    AssertDimension(other.impulse.size(), impulse.size());
    for (unsigned int i = 0; i < impulse.size(); ++i)
      impulse[i] += other.impulse[i];
  }


  template <int dim>
  void
  GrainForces<dim>::add(const StepReport &report)
  {
    const std::vector<double> *parts[] = {&report.grain_contact.impulse,
                                          &report.walls.impulse};
    for (unsigned int part = 0; part < 2; ++part)
      {
        AssertThrow(parts[part]->size() <= n_grains * dim, ExcInternalError());
        for (unsigned int i = 0; i < parts[part]->size(); ++i)
          impulse[part * n_grains * dim + i] += (*parts[part])[i];
      }
  }


  template <int dim>
  typename GrainForces<dim>::Mean
  GrainForces<dim>::take_mean(const double time, const MPI_Comm communicator)
  {
    std::vector<double> total(impulse.size());
    Utilities::MPI::sum(impulse, communicator, total);
    const double duration = time - window_start;
    Mean         mean;
    mean.contact.resize(n_grains);
    mean.wall.resize(n_grains);
    if (duration > 0)
      for (unsigned int g = 0; g < n_grains; ++g)
        for (unsigned int d = 0; d < dim; ++d)
          {
            mean.contact[g][d] = total[g * dim + d] / duration;
            mean.wall[g][d]    = total[(n_grains + g) * dim + d] / duration;
          }
    std::fill(impulse.begin(), impulse.end(), 0.);
    window_start = time;
    return mean;
  }


  template class GrainForces<2>;
  template class GrainForces<3>;
} // namespace gmpm
