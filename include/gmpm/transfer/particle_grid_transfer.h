#ifndef gmpm_transfer_particle_grid_transfer_h
#define gmpm_transfer_particle_grid_transfer_h

#include <gmpm/fields/grain_field.h>
#include <gmpm/grid/background_grid.h>
#include <gmpm/materials/material_model.h>
#include <gmpm/particles/material_points.h>
#include <gmpm/transfer/gimp_shape.h>
#include <gmpm/transfer/q1_shape.h>

#include <deal.II/base/symmetric_tensor.h>

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace gmpm
{
  /**
   * The particle <-> grid maps of one step (Section 3.3). locate() caches,
   * for every locally owned material point, its cell, grain, the grain's
   * DoFs at the point's nodes, and the shape values s(xi_i - xi_p) and
   * gradients grad_pi of Eq. (20) (Geometry/Shape functions: the Q1
   * functions of the point's cell, or uGIMP on 3^dim nodes around it);
   * every transfer of the step reuses the cache and none recomputes shape
   * functions.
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
     * (parameters::Boundary::wall_sides()), which no point may cross;
     * @p points_per_cell the k of the seeding sub-grid, whose sub-cell of
     * size h / k is a point's domain for uGIMP shape functions.
     */
    ParticleGridTransfer(
      const BackgroundGrid<dim>                              &grid,
      const GridNodes<dim>                                   &grid_nodes,
      MaterialPoints<dim>                                    &points,
      const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
      const std::vector<unsigned int>                        &grain_material,
      const std::array<bool, 2 *dim>                         &wall_sides = {},
      const unsigned int points_per_cell                                 = 2);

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

    /**
     * Whether internal_force() assembles the grid force. With keep, the
     * grains' force() and nodal stress are left as an earlier call at the
     * same new_velocity() made them (assembled_force_count() tells whether
     * one did), and only the points are visited: the implicit commit after
     * the Newton evaluation at the solution.
     */
    enum class GridForce
    {
      assemble,
      keep
    };

    InternalWork
    internal_force(const double      dt,
                   const double      theta,
                   const PointUpdate update,
                   Grains           &grains,
                   const GridForce   grid_force = GridForce::assemble);

    /**
     * How many times internal_force() has assembled a grid force since
     * this object was made: a grid force assembled at a count of n is
     * still in the grains' force() while the count is n.
     */
    unsigned long
    assembled_force_count() const;

    /** What grid_to_particles() measured for Eq. (85), on this rank. */
    struct TransferEnergy
    {
      /** sum_p m_p sum_i s_ip |v_i^1 - v_i^0|^2 = sum_i m_i |dv_i|^2 over
       *  the points of the grains that are not rigid. */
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
     * v^0, or x_p += dt u for the points of a grain g whose
     * @p rigid_velocity[g] holds a velocity u (a driven grain's prescribed
     * velocity over the step; @p rigid_velocity empty: none); then the
     * points are sorted into cells. A non-finite velocity or a point that
     * would cross a wall stops the run on every rank (before any point
     * moves), naming the grain and the location.
     */
    TransferEnergy
    grid_to_particles(
      const double                                      dt,
      const double                                      theta,
      const Grains                                     &grains,
      const std::vector<std::optional<Tensor<1, dim>>> &rigid_velocity = {});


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

    /**
     * The distinct lists of local DoFs of grain @p grain that one locally
     * owned point touches (node-major, dim per node), each of
     * dofs_per_point() entries: two unknowns of the grain are coupled by
     * the points only if one list holds both. With linear shape functions
     * these are the grain's footprint cells.
     */
    std::vector<const unsigned int *>
    point_stencils(const Grains &grains, const unsigned int grain) const;

    /** Entries of a list of point_stencils(): nodes per point times dim. */
    unsigned int
    dofs_per_point() const;

  private:
    template <unsigned int n>
    struct PointCache
    {
      static constexpr unsigned int n_point_nodes = n;
      double                       *properties;
      const unsigned int           *dofs;
      unsigned int                  grain;
      unsigned int                  cell;
      /** Position in the reference cell [0, 1]^dim. */
      Point<dim>     xi;
      double         shape_value[n];
      Tensor<1, dim> shape_grad[n];
    };
    struct LinearCache : PointCache<n_nodes>
    {
      /** The point lies on a face of its cell (a coordinate of xi is 0 or
       *  1), where some shape values are zero. */
      bool on_face;
    };
    struct GimpCache : PointCache<UniformGimpShape<dim>::n_nodes>
    {
      /** Lattice offset of the first node in each direction from the
       *  cell's lowest node (UniformGimpShape::evaluate()). */
      int first[dim];
    };

    /** Integer offset, along direction @p d, of node @p k of a point from
     *  the lowest node of the point's cell. */
    static int
    node_offset(const LinearCache &c,
                const unsigned int k,
                const unsigned int d);
    static int
    node_offset(const GimpCache &c, const unsigned int k, const unsigned int d);

    /** Call @p f with the cache of the shape functions in use. */
    template <class F>
    void
    visit_cache(const F &f) const;

    /**
     * The nodes a uGIMP point of a cell may touch: offsets -1 to 2 from the
     * cell's lowest node in each direction, 4^dim of them, node b at
     * offsets (b / 4^d) % 4 - 1. Per node the grain's first local DoF, or
     * numbers::invalid_unsigned_int outside the domain; complete is false
     * if a node inside the domain is outside the grain's footprint.
     */
    struct GimpBlock
    {
      static constexpr unsigned int n     = dim == 2 ? 16 : 64;
      unsigned int                  cell  = numbers::invalid_unsigned_int;
      unsigned int                  grain = numbers::invalid_unsigned_int;
      unsigned int                  first_dof[n];
      bool                          complete;
    };

    /** Fill @p block for the cell and grain of @p c. */
    void
    gimp_block(const GimpCache &c,
               const Grains    &grains,
               GimpBlock       &block) const;

    /**
     * The uGIMP DoFs of point @p c into @p dofs (dim per node) from the
     * @p block of its cell: a node outside the domain gets none (the DoFs
     * of the cell's lowest node and a zero weight), its value and gradient
     * taken out and the others renormalised (a partition of unity again,
     * with gradients summing to zero).
     */
    void
    gimp_stencil(GimpCache       &c,
                 const GimpBlock &block,
                 unsigned int    *dofs) const;

    /**
     * Rebuild, on every rank, the footprints of the grains that @p rebuild
     * flags on some rank (flags made the same on all ranks), from the cells
     * of their points in @p cache; false if none. Collective.
     */
    template <class Cache>
    bool
    rebuild_flagged_footprints(const std::vector<Cache> &cache,
                               Grains                   &grains,
                               std::vector<bool>        &rebuild) const;

    /** The properties, grain, cell and reference position of @p particle
     *  into @p c. */
    template <unsigned int n>
    static void
    locate_point(Particles::ParticleAccessor<dim> &particle, PointCache<n> &c);

    /** Cache the uGIMP functions of every point (in locate()). */
    void
    locate_gimp(Grains &grains);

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
    point_gradients(const LinearCache &c,
                    const double      *mass,
                    Tensor<1, dim> (&adjusted)[n_nodes]) const;

    /** uGIMP gradients are continuous and vanish where the values do: the
     *  cached ones. */
    const Tensor<1, dim> *
    point_gradients(const GimpCache &c,
                    const double *,
                    Tensor<1, dim> (&)[n_nodes]) const;

    /** Symmetric gradient (19) of the grain velocity @p v at a point with
     *  the shape gradients @p grad. */
    template <class Cache>
    SymmetricTensor<2, dim>
    strain_rate(const Cache          &c,
                const Tensor<1, dim> *grad,
                const double         *v) const;

    const BackgroundGrid<dim>                              &grid;
    const GridNodes<dim>                                   &grid_nodes;
    MaterialPoints<dim>                                    &points;
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials;
    const std::vector<unsigned int>                        &grain_material;
    const std::array<bool, 2 * dim>                         wall_sides;
    const Q1Shape<dim>                                      shape;
    const bool                                              gimp;
    const UniformGimpShape<dim>                             gimp_shape;
    std::vector<LinearCache>                                cache;
    std::vector<GimpCache>                                  gimp_cache;
    /** The DoFs of gimp_cache[j] at entries j * dofs_per_point(). */
    std::vector<unsigned int> gimp_dofs;
    /** The calls of internal_force() that assembled a grid force. */
    unsigned long n_assembled_forces = 0;
  };


  template <int dim>
  inline int
  ParticleGridTransfer<dim>::node_offset(const LinearCache &,
                                         const unsigned int k,
                                         const unsigned int d)
  {
    return (k >> d) & 1;
  }


  template <int dim>
  inline int
  ParticleGridTransfer<dim>::node_offset(const GimpCache   &c,
                                         const unsigned int k,
                                         const unsigned int d)
  {
    unsigned int q = k;
    for (unsigned int e = 0; e < d; ++e)
      q /= 3;
    return c.first[d] + int(q % 3);
  }


  template <int dim>
  template <unsigned int n>
  inline void
  ParticleGridTransfer<dim>::locate_point(
    Particles::ParticleAccessor<dim> &particle,
    PointCache<n>                    &c)
  {
    using PP     = PointProperties<dim>;
    c.properties = particle.get_properties().data();
    c.grain      = static_cast<unsigned int>(c.properties[PP::grain]);
    c.cell       = particle.get_surrounding_cell()->active_cell_index();
    c.xi         = particle.get_reference_location();
  }


  template <int dim>
  template <class F>
  inline void
  ParticleGridTransfer<dim>::visit_cache(const F &f) const
  {
    if (gimp)
      f(gimp_cache);
    else
      f(cache);
  }


  template <int dim>
  inline const Tensor<1, dim> *
  ParticleGridTransfer<dim>::point_gradients(const GimpCache &c,
                                             const double *,
                                             Tensor<1, dim> (&)[n_nodes]) const
  {
    return c.shape_grad;
  }


  template <int dim>
  inline const Tensor<1, dim> *
  ParticleGridTransfer<dim>::point_gradients(
    const LinearCache &c,
    const double      *mass,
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
  template <class Cache>
  inline SymmetricTensor<2, dim>
  ParticleGridTransfer<dim>::strain_rate(const Cache          &c,
                                         const Tensor<1, dim> *grad,
                                         const double         *v) const
  {
    Tensor<2, dim> grad_v;
    for (unsigned int k = 0; k < Cache::n_point_nodes; ++k)
      for (unsigned int d = 0; d < dim; ++d)
        grad_v[d] += v[c.dofs[k * dim + d]] * grad[k];
    return symmetrize(grad_v);
  }
} // namespace gmpm

#endif
