#ifndef gmpm_io_particle_frame_h
#define gmpm_io_particle_frame_h

#include <gmpm/materials/material_model.h>
#include <gmpm/particles/material_points.h>

#include <deal.II/base/data_out_base.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The locally owned material points as VTU vertices with the fields
   * grain, material (its index in Materials, from 0), velocity, stress
   * components, the stress as one 3 x 3 tensor field (with sigma_zz of
   * plane strain in 2D, for tensor glyphs and eigenvector filters), the
   * in-plane principal stresses sigma_1 >= sigma_2, their difference, the
   * von Mises stress, the equivalent plastic strain, the fringe value
   * (126), volume and mass.
   */
  template <int dim>
  class ParticleFrame : public DataOutInterface<0, dim>
  {
  public:
    /**
     * @p grain_material maps a grain to an entry of @p materials;
     * @p fringe_order is f_no of Eq. (126). Collective (the fringe needs the
     * largest stress difference over all ranks).
     */
    ParticleFrame(
      const MaterialPoints<dim>                              &points,
      const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
      const std::vector<unsigned int>                        &grain_material,
      const double                                            fringe_order);

    /** One patch per point, with one data row per dataset name. */
    const std::vector<DataOutBase::Patch<0, dim>> &
    get_patches() const override;

    /** The names of the data rows, in order. */
    std::vector<std::string>
    get_dataset_names() const override;

    /** The unit of each field (VTU output). */
    static std::map<std::string, std::string>
    physical_units();

  private:
    std::vector<
      std::tuple<unsigned int,
                 unsigned int,
                 std::string,
                 DataComponentInterpretation::DataComponentInterpretation>>
    get_nonscalar_data_ranges() const override;

    std::vector<DataOutBase::Patch<0, dim>> patches;
  };
} // namespace gmpm

#endif
