#ifndef gmpm_materials_material_model_h
#define gmpm_materials_material_model_h

#include <gmpm/parameters/materials.h>

#include <deal.II/base/symmetric_tensor.h>

#include <memory>

namespace gmpm
{
  using namespace dealii;

  /**
   * A constitutive model: the stress update sigma^1 = sigma^0 + T : de of
   * Eqs. (2), (40), (45) for a strain increment de. The update is a pure
   * function of its arguments, so trial states can be evaluated without
   * committing anything.
   */
  template <int dim>
  class MaterialModel
  {
  public:
    virtual ~MaterialModel() = default;

    /** The stress after the strain increment @p de from stress @p stress. */
    virtual SymmetricTensor<2, dim>
    updated_stress(const SymmetricTensor<2, dim> &stress,
                   const SymmetricTensor<2, dim> &de) const = 0;

    /** Strain energy density (1/2) e : T : e (J/m^3), Eq. (78). */
    virtual double
    strain_energy_density(const SymmetricTensor<2, dim> &strain) const = 0;

    /** Mass density (kg/m^3). */
    virtual double
    density() const = 0;

    /** Largest wave speed s (m/s), Eq. (121). */
    virtual double
    wave_speed() const = 0;
  };

  /** The model a material's parameters ask for. */
  template <int dim>
  std::unique_ptr<MaterialModel<dim>>
  create_material_model(const parameters::Material &material);
} // namespace gmpm

#endif
