#ifndef gmpm_io_particle_frame_h
#define gmpm_io_particle_frame_h

#include <gmpm/particles/material_points.h>

#include <deal.II/base/data_out_base.h>

#include <string>
#include <tuple>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The locally owned material points as VTU vertices with the fields
   * grain, velocity, stress components, the in-plane principal stress
   * difference sigma_1 - sigma_2, volume and mass.
   */
  template <int dim>
  class ParticleFrame : public DataOutInterface<0, dim>
  {
  public:
    explicit ParticleFrame(const MaterialPoints<dim> &points);

  private:
    const std::vector<DataOutBase::Patch<0, dim>> &
    get_patches() const override;

    std::vector<std::string>
    get_dataset_names() const override;

    std::vector<
      std::tuple<unsigned int,
                 unsigned int,
                 std::string,
                 DataComponentInterpretation::DataComponentInterpretation>>
    get_nonscalar_data_ranges() const override;

    std::vector<DataOutBase::Patch<0, dim>> patches;
  };

  /** In-plane (x-y) principal stress difference sigma_1 - sigma_2 >= 0. */
  template <int dim>
  double
  principal_stress_difference(const SymmetricTensor<2, dim> &stress);
} // namespace gmpm

#endif
