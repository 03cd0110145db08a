#ifndef gmpm_materials_material_model_h
#define gmpm_materials_material_model_h

#include <gmpm/parameters/materials.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/symmetric_tensor.h>

#include <memory>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /** What a constitutive update over one step gives (Eqs. (40), (45)). */
  template <int dim>
  struct StressUpdate
  {
    /** sigma^1, the in-plane (2D) or full (3D) stress at the step's end. */
    SymmetricTensor<2, dim> stress;
    /**
     * sigma^theta : (e_pl^1 - e_pl^0), the plastic work per unit volume
     * of Eq. (83) with sigma^theta = theta sigma^1 + (1 - theta) sigma^0,
     * out-of-plane components included (J/m^3); zero for elastic models.
     */
    double plastic_work = 0;
    /**
     * (sigma^1 - sigma^0) : (e_e^1 - e_e^0), the strain part of the
     * theta - 1/2 term of Eq. (85) per unit volume (J/m^3).
     */
    double elastic_stress_work = 0;
  };

  /**
   * A constitutive model of an isotropic grain material: the stress update
   * sigma^1 = sigma^0 + T : de of Eqs. (2), (40), (45) for a strain
   * increment de, with whatever plastic correction the model makes
   * (5)-(6). A model keeps the state it needs beyond stress and strain
   * (e.g. the equivalent plastic strain) in n_state_variables() numbers per
   * material point; an elastic model keeps none. The update is a pure
   * function of its arguments, so trial states can be evaluated without
   * committing anything.
   */
  template <int dim>
  class MaterialModel
  {
  public:
    /**
     * Elasticity T from the bulk modulus @p K (Pa) and shear modulus @p mu
     * (Pa); mass density @p rho (kg/m^3).
     */
    MaterialModel(const double K, const double mu, const double rho);

    virtual ~MaterialModel() = default;

    /** Numbers of internal state each material point of this model keeps. */
    virtual unsigned int
    n_state_variables() const;

    /**
     * The update over a step of length @p dt (s) from stress @p stress and
     * internal state @p state by the strain increment @p de; the state at
     * the end goes to @p new_state (as long as @p state). @p theta weights
     * the plastic work (83).
     */
    virtual StressUpdate<dim>
    update(const SymmetricTensor<2, dim> &stress,
           const ArrayView<const double> &state,
           const SymmetricTensor<2, dim> &de,
           const double                   dt,
           const double                   theta,
           const ArrayView<double>       &new_state) const = 0;

    /**
     * Stored elastic energy per unit volume (J/m^3), Eq. (78): (1/2)
     * e_e : T : e_e, from the total strain @p strain or the stress.
     */
    virtual double
    strain_energy_density(const SymmetricTensor<2, dim> &strain,
                          const SymmetricTensor<2, dim> &stress,
                          const ArrayView<const double> &state) const = 0;

    /**
     * The stress with its out-of-plane component: in 2D (plane strain)
     * sigma_zz, which the in-plane stress does not carry; in 3D the stress.
     */
    virtual SymmetricTensor<2, 3>
    full_stress(const SymmetricTensor<2, dim> &strain,
                const SymmetricTensor<2, dim> &stress,
                const ArrayView<const double> &state) const = 0;

    /** Equivalent plastic strain eps_p (-); zero for elastic models. */
    virtual double
    equivalent_plastic_strain(const ArrayView<const double> &state) const;

    /** Mass density (kg/m^3). */
    double
    density() const;

    /** Largest wave speed s = sqrt((K + 4/3 mu) / rho) (m/s), Eq. (121). */
    double
    wave_speed() const;

    /** Bulk modulus K (Pa) of the elasticity T. */
    double
    bulk_modulus() const;

    /** Shear modulus mu (Pa) of the elasticity T. */
    double
    shear_modulus() const;

  protected:
    /** Bulk modulus K, shear modulus mu (Pa), density rho (kg/m^3). */
    const double K;
    const double mu;
    const double rho;
  };

  /** The model a material's parameters ask for. */
  template <int dim>
  std::unique_ptr<MaterialModel<dim>>
  create_material_model(const parameters::Material &material);

  /** The models of all materials, in the order of the parameters. */
  template <int dim>
  std::vector<std::unique_ptr<MaterialModel<dim>>>
  create_material_models(const parameters::Materials &materials);

  /**
   * The fastest wave speed (121) of the materials that grains are made of,
   * @p grain_material[g] being that of grain g (m/s). A material no grain
   * uses does not set the explicit time step (122).
   */
  template <int dim>
  double
  max_wave_speed(
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material);

  /**
   * State variables per point of a run: the most that a material of a
   * grain needs (zero when every grain is elastic, whatever else is
   * declared).
   */
  template <int dim>
  unsigned int
  n_state_variables(
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material);

  /** A 2D (x-y) tensor as the in-plane part of a 3D one; 3D unchanged. */
  template <int dim>
  SymmetricTensor<2, 3>
  embed_in_3d(const SymmetricTensor<2, dim> &t, const double t_zz);

  /** The dim x dim part of a 3D tensor: in 2D its in-plane (x-y) part. */
  template <int dim>
  SymmetricTensor<2, dim>
  in_plane_part(const SymmetricTensor<2, 3> &t);
} // namespace gmpm

#endif
