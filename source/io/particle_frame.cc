#include <gmpm/diagnostics/stress_diagnostics.h>
#include <gmpm/io/particle_frame.h>
#include <gmpm/io/tensor_names.h>

#include <cmath>

namespace gmpm
{
  template <int dim>
  ParticleFrame<dim>::ParticleFrame(
    const MaterialPoints<dim>                              &points,
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material,
    const double                                            fringe_order)
  {
    using PP                        = PointProperties<dim>;
    const unsigned int       n_data = get_dataset_names().size();
    std::vector<PointStress> stress;
    stress.reserve(points.handler().n_locally_owned_particles());
    double max_difference = 0;
    for (const auto &particle : points.handler())
      {
        const ArrayView<const double> q = particle.get_properties();
        const unsigned int grain = static_cast<unsigned int>(q[PP::grain]);
        stress.push_back(point_stress(q, *materials[grain_material[grain]]));
        max_difference = std::max(max_difference, stress.back().difference);
      }
    max_difference = Utilities::MPI::max(max_difference, points.communicator());

    patches.reserve(stress.size());
    for (const auto &particle : points.handler())
      {
        DataOutBase::Patch<0, dim> patch;
        patch.vertices[0] = particle.get_location();
        patch.patch_index = patches.size();
        patch.data.reinit(n_data, 1);
        const double      *q     = particle.get_properties().data();
        const PointStress &p     = stress[patches.size()];
        const unsigned int grain = static_cast<unsigned int>(q[PP::grain]);
        unsigned int       r     = 0;
        patch.data(r++, 0)       = grain;
        patch.data(r++, 0)       = grain_material[grain];
        for (unsigned int d = 0; d < dim; ++d)
          patch.data(r++, 0) = q[PP::velocity + d];
        for (unsigned int k = 0; k < PP::n_sym; ++k)
          patch.data(r++, 0) = q[PP::stress + k];
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            patch.data(r++, 0) = p.full[i][j];
        patch.data(r++, 0) = p.sigma_1;
        patch.data(r++, 0) = p.sigma_2;
        patch.data(r++, 0) = p.difference;
        patch.data(r++, 0) = p.von_mises;
        patch.data(r++, 0) = p.plastic_strain;
        patch.data(r++, 0) =
          fringe_value(p.difference, max_difference, fringe_order);
        patch.data(r++, 0) = q[PP::volume];
        patch.data(r++, 0) = q[PP::mass];
        AssertThrow(r == n_data,
                    ExcMessage("Internal error: the particle output wrote " +
                               std::to_string(r) + " fields for " +
                               std::to_string(n_data) + " names."));
        patches.push_back(std::move(patch));
      }
  }


  template <int dim>
  const std::vector<DataOutBase::Patch<0, dim>> &
  ParticleFrame<dim>::get_patches() const
  {
    return patches;
  }


  template <int dim>
  std::vector<std::string>
  ParticleFrame<dim>::get_dataset_names() const
  {
    std::vector<std::string> names = {"grain", "material"};
    for (unsigned int d = 0; d < dim; ++d)
      names.emplace_back("velocity");
    for (const std::string &s : symmetric_tensor_names<dim>("stress_"))
      names.push_back(s);
    for (unsigned int k = 0; k < 9; ++k)
      names.emplace_back("stress");
    names.emplace_back("principal_stress_1");
    names.emplace_back("principal_stress_2");
    names.emplace_back("principal_stress_difference");
    names.emplace_back("von_mises_stress");
    names.emplace_back("equivalent_plastic_strain");
    names.emplace_back("fringe");
    names.emplace_back("volume");
    names.emplace_back("mass");
    return names;
  }


  template <int dim>
  std::vector<
    std::tuple<unsigned int,
               unsigned int,
               std::string,
               DataComponentInterpretation::DataComponentInterpretation>>
  ParticleFrame<dim>::get_nonscalar_data_ranges() const
  {
    using PP = PointProperties<dim>;
    return {
      std::make_tuple(2,
                      1 + dim,
                      std::string("velocity"),
                      DataComponentInterpretation::component_is_part_of_vector),
      std::make_tuple(
        2 + dim + PP::n_sym,
        2 + dim + PP::n_sym + 8,
        std::string("stress"),
        DataComponentInterpretation::component_is_part_of_tensor)};
  }


  template <int dim>
  std::map<std::string, std::string>
  ParticleFrame<dim>::physical_units()
  {
    std::map<std::string, std::string> units = {
      {"velocity", "m/s"},
      {"stress", "Pa"},
      {"principal_stress_1", "Pa"},
      {"principal_stress_2", "Pa"},
      {"principal_stress_difference", "Pa"},
      {"von_mises_stress", "Pa"},
      {"equivalent_plastic_strain", "dimensionless"},
      {"fringe", "dimensionless"},
      {"volume", dim == 2 ? "m**2/m" : "m**3"},
      {"mass", dim == 2 ? "kg/m" : "kg"}};
    for (const std::string &s : symmetric_tensor_names<dim>("stress_"))
      units[s] = "Pa";
    return units;
  }


  template class ParticleFrame<2>;
  template class ParticleFrame<3>;
} // namespace gmpm
