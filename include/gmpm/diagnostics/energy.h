#ifndef gmpm_diagnostics_energy_h
#define gmpm_diagnostics_energy_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/particles/material_points.h>

#include <deal.II/base/tensor.h>

#include <memory>
#include <vector>

namespace gmpm
{
  /** Energies and momentum of the state at one time level (Section 4.3). */
  template <int dim>
  struct EnergyBalance
  {
    /** k = sum_p m_p v_p^2 / 2, Eq. (28). */
    double particle_kinetic;
    /** K = sum_gi m_gi v_gi^2 / 2 with the lumped mass; K <= k. */
    double grid_kinetic;
    /** s = sum_p V_p e_e,p : T : e_e,p / 2, Eq. (78), elastic strain. */
    double strain;
    /** sum_p m_p v_p. */
    Tensor<1, dim> momentum;
    /** sum_p m_p. */
    double                mass;
    types::particle_index n_points;
    /** Smallest and largest volume ratio V_p / V_p^0 = V_p rho / m_p over
     *  the points (-): how far the small-strain model is stretched. */
    double min_volume_ratio;
    double max_volume_ratio;

    /** k + s, the total energy E of Section 4.3. */
    double
    total() const;
  };

  /**
   * Evaluate the energies of the particles and of the grid fields (which
   * must hold the transfer of the same particles), summed over ranks.
   */
  template <int dim>
  EnergyBalance<dim>
  compute_energy_balance(
    const MaterialPoints<dim>                              &points,
    const std::vector<std::unique_ptr<GrainField<dim>>>    &grains,
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material,
    const MPI_Comm                                          communicator);
} // namespace gmpm

#endif
