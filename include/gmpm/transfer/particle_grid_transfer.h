#ifndef gmpm_transfer_particle_grid_transfer_h
#define gmpm_transfer_particle_grid_transfer_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/q1_shape.h>

#include <deal.II/base/symmetric_tensor.h>

#include <memory>
#include <vector>

namespace gmpm
{
  /**
   * The particle <-> grid maps of one step (Section 3.3). locate() caches,
   * for every locally owned material point, its cell, grain, the grain's
   * DoFs on that cell, and the Q1 shape values s(xi_i - xi_p) and gradients
   * grad_pi of Eq. (20); every transfer of the step reuses the cache and
   * none recomputes shape functions.
   */
  template <int dim>
  class ParticleGridTransfer
  {
  public:
    static constexpr unsigned int n_nodes =
      GeometryInfo<dim>::vertices_per_cell;
    using Grains = std::vector<std::unique_ptr<GrainField<dim>>>;

    /**
     * @p grain_material maps a grain to an entry of @p materials.
     */
    ParticleGridTransfer(
      const BackgroundGrid<dim>                              &grid,
      MaterialPoints<dim>                                    &points,
      const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
      const std::vector<unsigned int>                        &grain_material);

    /**
     * Step 1-2 of a step: cache shape functions of every point and rebuild
     * the footprint of each grain that has a point outside it. Collective.
     */
    void
    locate(Grains &grains);

    /**
     * Eqs. (36)-(37) with the lumped mass: m_gi = sum_p m_p s_ip and
     * m_gi v_gi = sum_p m_p v_p s_ip, summed over ranks; then
     * v_gi = momentum / mass with ghosts. With @p contact_fields also the
     * mass gradient (48) and point volume (55) at the nodes.
     */
    void
    particles_to_grid(Grains &grains, const bool contact_fields) const;

    /**
     * Rate of strain at every point from the grid velocity v^0, Eq. (19),
     * cached for the stress update. Returns the largest (de/dt)_max of
     * Eq. (120) over all ranks.
     */
    double
    compute_strain_rates(const Grains &grains);

    /**
     * Explicit stress update and internal force: the strain increment
     * (46), volume (44) and stress (45) of every point, then
     * f_gi = -sum_p grad_pi . sigma_p V_p, the first term of Eq. (47),
     * summed over ranks into each grain's force vector.
     */
    void
    update_stress_and_internal_force(const double dt, Grains &grains);

    /**
     * Eqs. (42)-(43) with the grid velocities v^0 (velocity()) and v^1
     * (new_velocity()): v_p += sum_i s_ip (v_i^1 - v_i^0) and
     * x_p += dt sum_i s_ip v_i^1; then the points are sorted into cells.
     */
    void
    grid_to_particles(const double dt, const Grains &grains);


  private:
    struct PointCache
    {
      double                 *properties;
      const unsigned int     *dofs;
      unsigned int            grain;
      unsigned int            cell;
      double                  shape_value[n_nodes];
      Tensor<1, dim>          shape_grad[n_nodes];
      SymmetricTensor<2, dim> strain_rate;
    };

    const BackgroundGrid<dim>                              &grid;
    MaterialPoints<dim>                                    &points;
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials;
    const std::vector<unsigned int>                        &grain_material;
    const Q1Shape<dim>                                      shape;
    std::vector<PointCache>                                 cache;
  };
} // namespace gmpm

#endif
