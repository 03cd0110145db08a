#ifndef gmpm_transfer_particle_grid_transfer_h
#define gmpm_transfer_particle_grid_transfer_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/q1_shape.h>

#include <deal.II/base/symmetric_tensor.h>

#include <array>
#include <functional>
#include <limits>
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
     * @p grain_material maps a grain to an entry of @p materials;
     * @p wall_sides marks the sides of the domain that are walls
     * (parameters::Boundary::wall_sides()), which no point may cross.
     */
    ParticleGridTransfer(
      const BackgroundGrid<dim>                              &grid,
      const GridNodes<dim>                                   &grid_nodes,
      MaterialPoints<dim>                                    &points,
      const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
      const std::vector<unsigned int>                        &grain_material,
      const std::array<bool, 2 *dim>                         &wall_sides = {});

    /**
     * Step 1-2 of a step: cache shape functions of every point and rebuild
     * the footprint of each grain that has a point outside it. Collective.
     */
    void
    locate(Grains &grains);

    /** The nodal fields particles_to_grid() fills besides mass and momentum. */
    enum class ContactFields
    {
      /** None: no contact in the scene. */
      none,
      /** The mass gradient (48) and point volume (55). */
      normals,
      /** Those and the mass offset of the gap checks (Contact detection). */
      normals_and_offsets
    };

    /**
     * Eqs. (36)-(37) with the lumped mass: m_gi = sum_p m_p s_ip and
     * m_gi v_gi = sum_p m_p v_p s_ip, summed over ranks; then
     * v_gi = momentum / mass with ghosts; and the @p contact_fields.
     */
    void
    particles_to_grid(Grains &grains, const ContactFields contact_fields) const;

    /**
     * Largest rate of strain (de/dt)_max of Eq. (120) over all points and
     * ranks, from the grid velocity v^0, Eq. (19).
     */
    double
    max_strain_rate(const Grains &grains) const;

    /** Largest point speed |v_p| (m/s) over all points and ranks. */
    double
    max_point_speed() const;

    /**
     * Internal force f_gi = -sum_p grad_pi . sigma_p^theta V_p^theta, the
     * first term of Eqs. (41) and (47), summed over ranks into each
     * grain's force(): the strain increment (38) from each grain's
     * new_velocity() over @p dt, the volume (39) and stress (40) at level
     * 1, and sigma^theta = theta sigma^1 + (1 - theta) sigma^0 (likewise
     * V). With theta = 1 and the constrained v^0 in new_velocity() this is
     * the explicit update (44)-(46). Bonds get the mass-weighted nodal stress
     * of sigma^theta.
     *
     * With PointUpdate::commit the points take e^1, V^1, sigma^1 and the
     * material state at level 1, and the result holds this rank's work
     * sums; with PointUpdate::trial no point changes and only
     * min_volume_ratio is set.
     */
    enum class PointUpdate
    {
      /** A trial state of the implicit solve: the points keep theirs. */
      trial,
      /** The step's update: the points take the state at level 1. */
      commit
    };

    struct InternalWork
    {
      /**
       * sum_p V_p^theta (sigma^1 - sigma^0) : (e_e^1 - e_e^0), the strain
       * part of the theta - 1/2 term of Eq. (85) (J; J/m in 2D).
       */
      double elastic_stress_work = 0;
      /** -P of Eq. (83): sum_p V_p^theta sigma^theta : de_pl (J; J/m). */
      double plastic_dissipation = 0;
      /** s^1 - s^0, the change of the strain energy of Eq. (78) (J; J/m). */
      double strain_energy_change = 0;
      /** The smallest V^1 / V^0 = 1 + tr de of Eq. (39) on this rank. */
      double min_volume_ratio = std::numeric_limits<double>::infinity();
    };

    InternalWork
    internal_force(const double      dt,
                   const double      theta,
                   const PointUpdate update,
                   Grains           &grains);

    /** What grid_to_particles() measured for Eq. (85), on this rank. */
    struct TransferEnergy
    {
      /** sum_p m_p sum_i s_ip |v_i^1 - v_i^0|^2 = sum_i m_i |dv_i|^2. */
      double grid_velocity_change = 0;
      /** -L of Eq. (84): the lumped-mass decrement, >= 0. */
      double lumped_mass_decrement = 0;
      /** Per grain, sum_p m_p (x_p^1 - x_p^0) before any periodic wrap
       *  (kg m; kg in 2D); the work of gravity g on the grain is g times
       *  it. */
      std::vector<Tensor<1, dim>> mass_displacement;
    };

    /**
     * Eqs. (42)-(43) with the grid velocities v^0 (velocity()) and v^1
     * (new_velocity()): v_p += sum_i s_ip (v_i^1 - v_i^0) and
     * x_p += dt sum_i s_ip v_i^theta, v^theta = theta v^1 + (1 - theta)
     * v^0; then the points are sorted into cells. A non-finite velocity or
     * a point that would cross a wall stops the run on every rank (before
     * any point moves), naming the grain and the location.
     */
    TransferEnergy
    grid_to_particles(const double  dt,
                      const double  theta,
                      const Grains &grains);


    /**
     * Call @p f(grain, cell, xi, properties) for every locally owned point
     * located by the last locate(): @p cell is the lattice index of the
     * lowest node of the point's cell (BackgroundGrid::node_index()),
     * @p xi the point's position in it, in [0, 1]^dim, and @p properties
     * its PointProperties.
     */
    void
    for_each_point(
      const Grains                              &grains,
      const std::function<void(unsigned int,
                               const std::array<unsigned int, dim> &,
                               const Point<dim> &,
                               const double *)> &f) const;

    /** The material of grain @p grain. */
    const MaterialModel<dim> &
    material(const unsigned int grain) const;

  private:
    struct PointCache
    {
      double             *properties;
      const unsigned int *dofs;
      unsigned int        grain;
      unsigned int        cell;
      /** Position in the reference cell [0, 1]^dim. */
      Point<dim>     xi;
      double         shape_value[n_nodes];
      Tensor<1, dim> shape_grad[n_nodes];
      /** The point lies on a face of its cell (a coordinate of xi is 0 or
       *  1), where some shape values are zero. */
      bool on_face;
    };

    /**
     * The shape gradients of point @p c for its strain rate and internal
     * force, given the grain's nodal mass @p mass: those of its cell,
     * except on a face, where a node with zero shape value may have no
     * mass at all (a grain whose points lie on faces): its velocity is
     * undefined (zero), and it hands its gradient to the nodes with mass
     * in proportion to their shape values. The gradients still sum to
     * zero, so a rigid motion has no strain rate and the forces of a point
     * sum to zero (momentum is kept). A periodic image node (its mass
     * folded onto the lower node) with zero shape value counts as massless
     * too: the gradient is then one-sided, still consistent.
     */
    const Tensor<1, dim> *
    point_gradients(const PointCache &c,
                    const double     *mass,
                    Tensor<1, dim> (&adjusted)[n_nodes]) const;

    /** Symmetric gradient (19) of the grain velocity @p v at a point with
     *  the shape gradients @p grad. */
    SymmetricTensor<2, dim>
    strain_rate(const PointCache     &c,
                const Tensor<1, dim> *grad,
                const double         *v) const;

    const BackgroundGrid<dim>                              &grid;
    const GridNodes<dim>                                   &grid_nodes;
    MaterialPoints<dim>                                    &points;
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials;
    const std::vector<unsigned int>                        &grain_material;
    const std::array<bool, 2 * dim>                         wall_sides;
    const Q1Shape<dim>                                      shape;
    std::vector<PointCache>                                 cache;
  };


  template <int dim>
  inline const Tensor<1, dim> *
  ParticleGridTransfer<dim>::point_gradients(
    const PointCache &c,
    const double     *mass,
    Tensor<1, dim> (&adjusted)[n_nodes]) const
  {
    if (!c.on_face)
      return c.shape_grad;
    Tensor<1, dim> orphaned;
    for (unsigned int k = 0; k < n_nodes; ++k)
      if (c.shape_value[k] == 0 && mass[c.dofs[k * dim]] == 0)
        {
          orphaned += c.shape_grad[k];
          adjusted[k] = 0;
        }
      else
        adjusted[k] = c.shape_grad[k];
    for (unsigned int k = 0; k < n_nodes; ++k)
      adjusted[k] += c.shape_value[k] * orphaned;
    return adjusted;
  }


  template <int dim>
  inline SymmetricTensor<2, dim>
  ParticleGridTransfer<dim>::strain_rate(const PointCache     &c,
                                         const Tensor<1, dim> *grad,
                                         const double         *v) const
  {
    Tensor<2, dim> grad_v;
    for (unsigned int k = 0; k < n_nodes; ++k)
      for (unsigned int d = 0; d < dim; ++d)
        grad_v[d] += v[c.dofs[k * dim + d]] * grad[k];
    return symmetrize(grad_v);
  }
} // namespace gmpm

#endif
