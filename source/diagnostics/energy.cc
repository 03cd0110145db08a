#include <gmpm/diagnostics/energy.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <limits>

namespace gmpm
{
  template <int dim>
  double
  EnergyBalance<dim>::total() const
  {
    return particle_kinetic + strain;
  }


  template <int dim>
  EnergyBalance<dim>
  compute_energy_balance(
    const MaterialPoints<dim>                              &points,
    const std::vector<std::unique_ptr<GrainField<dim>>>    &grains,
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material,
    const MPI_Comm                                          communicator)
  {
    using PP = PointProperties<dim>;
    // Summed in one reduction: k, K, s, mass, momentum.
    std::vector<double> sums(4 + dim, 0.);
    double              min_ratio = std::numeric_limits<double>::max();
    double              max_ratio = 0;
    for (const auto &particle : points.handler())
      {
        const ArrayView<const double> q = particle.get_properties();
        const double                  m = q[PP::mass];
        const Tensor<1, dim>          v = PP::get_velocity(q.data());
        sums[0] += 0.5 * m * v.norm_square();
        const unsigned int grain = static_cast<unsigned int>(q[PP::grain]);
        const MaterialModel<dim> &model = *materials[grain_material[grain]];
        sums[2] +=
          q[PP::volume] *
          model.strain_energy_density(PP::get_tensor(q.data(), PP::strain),
                                      PP::get_tensor(q.data(), PP::stress),
                                      PP::get_state(q.data(),
                                                    model.n_state_variables()));
        sums[3] += m;
        const double ratio = q[PP::volume] * model.density() / m;
        min_ratio          = std::min(min_ratio, ratio);
        max_ratio          = std::max(max_ratio, ratio);
        for (unsigned int d = 0; d < dim; ++d)
          sums[4 + d] += m * v[d];
      }
    for (const auto &grain : grains)
      {
        const auto &mass = grain->mass();
        const auto &p    = grain->momentum();
        for (unsigned int i = 0; i < mass.locally_owned_size(); ++i)
          if (mass.local_element(i) > 0)
            sums[1] += 0.5 * p.local_element(i) * p.local_element(i) /
                       mass.local_element(i);
      }
    Utilities::MPI::sum(sums, communicator, sums);

    EnergyBalance<dim> e;
    e.particle_kinetic = sums[0];
    e.grid_kinetic     = sums[1];
    e.strain           = sums[2];
    e.mass             = sums[3];
    for (unsigned int d = 0; d < dim; ++d)
      e.momentum[d] = sums[4 + d];
    e.n_points         = points.n_global_points();
    e.min_volume_ratio = Utilities::MPI::min(min_ratio, communicator);
    e.max_volume_ratio = Utilities::MPI::max(max_ratio, communicator);
    return e;
  }


  template struct EnergyBalance<2>;
  template struct EnergyBalance<3>;
  template EnergyBalance<2>
  compute_energy_balance<2>(
    const MaterialPoints<2> &,
    const std::vector<std::unique_ptr<GrainField<2>>> &,
    const std::vector<std::unique_ptr<MaterialModel<2>>> &,
    const std::vector<unsigned int> &,
    const MPI_Comm);
  template EnergyBalance<3>
  compute_energy_balance<3>(
    const MaterialPoints<3> &,
    const std::vector<std::unique_ptr<GrainField<3>>> &,
    const std::vector<std::unique_ptr<MaterialModel<3>>> &,
    const std::vector<unsigned int> &,
    const MPI_Comm);
} // namespace gmpm
