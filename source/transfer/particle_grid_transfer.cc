#include <gmpm/fields/footprints.h>
#include <gmpm/io/collective_check.h>
#include <gmpm/parameters/boundary.h>
#include <gmpm/transfer/particle_grid_transfer.h>

#include <deal.II/base/mpi.h>

#include <deal.II/fe/fe_q.h>

#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

namespace gmpm
{
  template <int dim>
  ParticleGridTransfer<dim>::ParticleGridTransfer(
    const BackgroundGrid<dim>                              &grid,
    const GridNodes<dim>                                   &grid_nodes,
    MaterialPoints<dim>                                    &points,
    const std::vector<std::unique_ptr<MaterialModel<dim>>> &materials,
    const std::vector<unsigned int>                        &grain_material,
    const std::array<bool, 2 * dim>                        &wall_sides,
    const unsigned int                                      points_per_cell)
    : grid(grid)
    , grid_nodes(grid_nodes)
    , points(points)
    , materials(materials)
    , grain_material(grain_material)
    , wall_sides(wall_sides)
    , shape(FE_Q<dim>(1))
    , gimp(grid.shape_functions() == parameters::ShapeFunctions::uniform_gimp)
    , gimp_shape(0.5 / points_per_cell)
  {}


  template <int dim>
  void
  ParticleGridTransfer<dim>::locate(Grains &grains)
  {
    if (gimp)
      {
        locate_gimp(grains);
        return;
      }
    Tensor<1, dim> inverse_h;
    for (unsigned int d = 0; d < dim; ++d)
      inverse_h[d] = 1. / grid.cell_size()[d];
    auto &handler = points.handler();

    cache.resize(handler.n_locally_owned_particles());
    std::vector<bool> rebuild(grains.size(), false);
    unsigned int      j = 0;
    for (auto particle = handler.begin(); particle != handler.end();
         ++particle, ++j)
      {
        LinearCache &c = cache[j];
        locate_point(*particle, c);
        c.on_face = false;
        for (unsigned int d = 0; d < dim; ++d)
          c.on_face = c.on_face || c.xi[d] == 0. || c.xi[d] == 1.;
        Q1Shape<dim>::evaluate(c.xi, c.shape_value, c.shape_grad);
        // Eq. (20) on a Cartesian cell: grad = (d xi / dx) d s / d xi.
        for (unsigned int k = 0; k < n_nodes; ++k)
          for (unsigned int d = 0; d < dim; ++d)
            c.shape_grad[k][d] *= inverse_h[d];
        // Points of a cell come one after the other: look the footprint
        // up once per cell and grain.
        if (j > 0 && c.cell == cache[j - 1].cell &&
            c.grain == cache[j - 1].grain)
          c.dofs = cache[j - 1].dofs;
        else
          c.dofs = grains[c.grain]->cell_dofs(c.cell);
        if (c.dofs == nullptr)
          rebuild[c.grain] = true;
      }

    if (rebuild_flagged_footprints(cache, grains, rebuild))
      for (LinearCache &c : cache)
        if (rebuild[c.grain])
          c.dofs = grains[c.grain]->cell_dofs(c.cell);
  }


  template <int dim>
  template <class Cache>
  bool
  ParticleGridTransfer<dim>::rebuild_flagged_footprints(
    const std::vector<Cache> &cache,
    Grains                   &grains,
    std::vector<bool>        &rebuild) const
  {
    // Every rank rebuilds the same grains (the DoF distribution is
    // collective).
    std::vector<unsigned int> flags(rebuild.begin(), rebuild.end());
    Utilities::MPI::max(flags, grid.triangulation().get_communicator(), flags);
    bool any = false;
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        rebuild[g] = flags[g] != 0;
        any        = any || rebuild[g];
      }
    if (!any)
      return false;
    std::vector<std::vector<unsigned int>> occupied(grains.size());
    for (const Cache &c : cache)
      if (rebuild[c.grain])
        occupied[c.grain].push_back(c.cell);
    rebuild_footprints(grid, grid_nodes, grains, rebuild, occupied);
    return true;
  }


  template <int dim>
  void
  ParticleGridTransfer<dim>::gimp_block(const GimpCache &c,
                                        const Grains    &grains,
                                        GimpBlock       &block) const
  {
    block.cell                       = c.cell;
    block.grain                      = c.grain;
    block.complete                   = true;
    const GrainField<dim> &grain     = *grains[c.grain];
    const unsigned int    *cell_dofs = grain.cell_dofs(c.cell);
    if (cell_dofs == nullptr)
      {
        block.complete = false;
        return;
      }
    const std::array<unsigned int, dim> &lowest =
      grain.dof_node_index(cell_dofs[0]);
    for (unsigned int b = 0; b < GimpBlock::n; ++b)
      {
        std::array<int, dim> index;
        bool                 inside = true;
        for (unsigned int d = 0, q = b; d < dim; ++d, q /= 4)
          {
            index[d] = int(lowest[d]) + int(q % 4) - 1;
            inside =
              inside && index[d] >= 0 && index[d] <= int(grid.n_cells_along(d));
          }
        block.first_dof[b] =
          inside ? grain.node_dof(index) : numbers::invalid_unsigned_int;
        block.complete =
          block.complete &&
          (!inside || block.first_dof[b] != numbers::invalid_unsigned_int);
      }
  }


  template <int dim>
  void
  ParticleGridTransfer<dim>::gimp_stencil(GimpCache       &c,
                                          const GimpBlock &block,
                                          unsigned int    *dofs) const
  {
    constexpr unsigned int n = GimpCache::n_point_nodes;
    // Block entry of the point's first node, offsets first + 1 in 0..3.
    unsigned int origin = 0;
    for (unsigned int d = 0, stride = 1; d < dim; ++d, stride *= 4)
      origin += (c.first[d] + 1) * stride;
    const unsigned int lowest = block.first_dof[1 + (dim == 2 ? 4 : 4 + 16)];
    double             kept   = 0;
    bool               cut    = false;
    Tensor<1, dim>     orphaned;
    for (unsigned int k = 0; k < n; ++k)
      {
        unsigned int entry = origin;
        for (unsigned int d = 0, q = k, stride = 1; d < dim;
             ++d, q /= 3, stride *= 4)
          entry += (q % 3) * stride;
        const unsigned int first = block.first_dof[entry];
        if (first == numbers::invalid_unsigned_int)
          {
            // Outside the domain: the node does not exist.
            cut = cut || c.shape_value[k] != 0;
            orphaned += c.shape_grad[k];
            c.shape_value[k] = 0;
            c.shape_grad[k]  = 0;
            for (unsigned int d = 0; d < dim; ++d)
              dofs[k * dim + d] = lowest + d;
          }
        else
          {
            kept += c.shape_value[k];
            for (unsigned int d = 0; d < dim; ++d)
              dofs[k * dim + d] = first + d;
          }
      }
    if (cut)
      // The point's domain reaches past the last node: S_k / T and its gradient
      // (grad S_k - (S_k / T) grad T) / T, with grad T = -orphaned.
      for (unsigned int k = 0; k < n; ++k)
        {
          c.shape_value[k] /= kept;
          c.shape_grad[k] =
            (c.shape_grad[k] + c.shape_value[k] * orphaned) / kept;
        }
  }


  template <int dim>
  void
  ParticleGridTransfer<dim>::locate_gimp(Grains &grains)
  {
    constexpr unsigned int n = GimpCache::n_point_nodes;
    Tensor<1, dim>         inverse_h;
    for (unsigned int d = 0; d < dim; ++d)
      inverse_h[d] = 1. / grid.cell_size()[d];
    auto &handler = points.handler();

    // Values and gradients (20) (the renormalisation of gimp_stencil()
    // changes them).
    const auto evaluate = [&](GimpCache &c) {
      gimp_shape.evaluate(c.xi, c.first, c.shape_value, c.shape_grad);
      for (unsigned int k = 0; k < n; ++k)
        for (unsigned int d = 0; d < dim; ++d)
          c.shape_grad[k][d] *= inverse_h[d];
    };
    gimp_cache.resize(handler.n_locally_owned_particles());
    gimp_dofs.resize(gimp_cache.size() * n * dim);
    std::vector<bool> rebuild(grains.size(), false);
    GimpBlock         block;
    unsigned int      j = 0;
    for (auto particle = handler.begin(); particle != handler.end();
         ++particle, ++j)
      {
        GimpCache &c = gimp_cache[j];
        locate_point(*particle, c);
        c.dofs = gimp_dofs.data() + std::size_t(j) * n * dim;
        evaluate(c);
        // Points of a cell come one after the other: one block per cell
        // and grain.
        if (c.cell != block.cell || c.grain != block.grain)
          gimp_block(c, grains, block);
        if (block.complete)
          gimp_stencil(c, block, gimp_dofs.data() + std::size_t(j) * n * dim);
        else
          rebuild[c.grain] = true;
      }

    if (!rebuild_flagged_footprints(gimp_cache, grains, rebuild))
      return;
    // The footprint holds the nodes of the cells around every occupied
    // cell, so every point's nodes are found now.
    block.cell = numbers::invalid_unsigned_int;
    j          = 0;
    for (auto particle = handler.begin(); particle != handler.end();
         ++particle, ++j)
      {
        GimpCache &c = gimp_cache[j];
        if (!rebuild[c.grain])
          continue;
        evaluate(c);
        if (c.cell != block.cell || c.grain != block.grain)
          gimp_block(c, grains, block);
        AssertThrow(block.complete, ExcInternalError());
        gimp_stencil(c, block, gimp_dofs.data() + std::size_t(j) * n * dim);
      }
  }


  template <int dim>
  std::vector<const unsigned int *>
  ParticleGridTransfer<dim>::point_stencils(const Grains      &grains,
                                            const unsigned int grain) const
  {
    std::vector<const unsigned int *> stencils;
    if (!gimp)
      {
        for (const unsigned int cell : grains[grain]->owned_cells())
          stencils.push_back(grains[grain]->cell_dofs(cell));
        return stencils;
      }
    // Points of one cell in one half of it in every direction have the
    // same nodes.
    std::set<std::pair<unsigned int, unsigned int>> seen;
    for (const GimpCache &c : gimp_cache)
      if (c.grain == grain)
        {
          unsigned int half = 0;
          for (unsigned int d = 0; d < dim; ++d)
            half |= (c.first[d] + 1) << d;
          if (seen.emplace(c.cell, half).second)
            stencils.push_back(c.dofs);
        }
    return stencils;
  }


  template <int dim>
  unsigned int
  ParticleGridTransfer<dim>::dofs_per_point() const
  {
    return (gimp ? GimpCache::n_point_nodes : n_nodes) * dim;
  }


  template <int dim>
  void
  ParticleGridTransfer<dim>::particles_to_grid(
    Grains             &grains,
    const ContactFields contact_fields) const
  {
    using PP = PointProperties<dim>;
    for (auto &grain : grains)
      grain->zero();
    std::vector<double *> mass(grains.size()), momentum(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        mass[g]     = grains[g]->mass().begin();
        momentum[g] = grains[g]->momentum().begin();
      }

    visit_cache([&](const auto &cache) {
      for (const auto &c : cache)
        {
          const double  m_p = c.properties[PP::mass];
          const double *v_p = c.properties + PP::velocity;
          double       *m   = mass[c.grain];
          double       *p   = momentum[c.grain];
          for (unsigned int k = 0; k < c.n_point_nodes; ++k)
            {
              const double w = m_p * c.shape_value[k];
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const unsigned int i = c.dofs[k * dim + d];
                  m[i] += w;
                  p[i] += w * v_p[d];
                }
            }
        }
    });

    const bool offsets = contact_fields == ContactFields::normals_and_offsets;
    if (contact_fields != ContactFields::none)
      {
        std::vector<double *> gradient(grains.size()), volume(grains.size()),
          offset(grains.size());
        for (unsigned int g = 0; g < grains.size(); ++g)
          {
            gradient[g] = grains[g]->mass_gradient().begin();
            volume[g]   = grains[g]->point_volume().begin();
            offset[g]   = grains[g]->mass_offset().begin();
          }
        const Tensor<1, dim> h = grid.cell_size();
        visit_cache([&](const auto &cache) {
          for (const auto &c : cache)
            {
              const double m_p  = c.properties[PP::mass];
              const double V_p  = c.properties[PP::volume];
              double      *grad = gradient[c.grain];
              double      *vol  = volume[c.grain];
              double      *off  = offset[c.grain];
              for (unsigned int k = 0; k < c.n_point_nodes; ++k)
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    const unsigned int i = c.dofs[k * dim + d];
                    grad[i] += m_p * c.shape_grad[k][d]; // Eq. (48)
                    vol[i] += V_p * c.shape_value[k];    // Eq. (55)
                    // x_p - x_k from the cell, so periodic sides need no
                    // care.
                    if (offsets)
                      off[i] += m_p * c.shape_value[k] *
                                (c.xi[d] - node_offset(c, k, d)) * h[d];
                  }
            }
        });
      }

    for (auto &grain : grains)
      {
        std::vector<typename GrainField<dim>::Vector *> vectors = {
          &grain->mass(), &grain->momentum()};
        if (contact_fields != ContactFields::none)
          {
            vectors.push_back(&grain->mass_gradient());
            vectors.push_back(&grain->point_volume());
          }
        if (offsets)
          vectors.push_back(&grain->mass_offset());
        for (auto *v : vectors)
          grain->assemble(*v);
        grain->velocity_from_momentum(grain->momentum(), grain->velocity());
      }
  }


  template <int dim>
  double
  ParticleGridTransfer<dim>::max_strain_rate(const Grains &grains) const
  {
    std::vector<const double *> velocity(grains.size()), mass(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        velocity[g] = grains[g]->velocity().begin();
        mass[g]     = grains[g]->mass().begin();
      }

    double         max_rate_square = 0;
    Tensor<1, dim> adjusted[n_nodes];
    visit_cache([&](const auto &cache) {
      for (const auto &c : cache)
        {
          const SymmetricTensor<2, dim> rate =
            strain_rate(c,
                        point_gradients(c, mass[c.grain], adjusted),
                        velocity[c.grain]); // Eq. (19)
          // Eq. (120): (1/4)(grad v + grad v^T) : (grad v + grad v^T).
          max_rate_square = std::max(max_rate_square, rate * rate);
        }
    });
    return std::sqrt(
      Utilities::MPI::max(max_rate_square,
                          grid.triangulation().get_communicator()));
  }


  template <int dim>
  double
  ParticleGridTransfer<dim>::max_point_speed() const
  {
    using PP                = PointProperties<dim>;
    double max_speed_square = 0;
    visit_cache([&](const auto &cache) {
      for (const auto &c : cache)
        max_speed_square =
          std::max(max_speed_square,
                   PP::get_velocity(c.properties).norm_square());
    });
    return std::sqrt(
      Utilities::MPI::max(max_speed_square,
                          grid.triangulation().get_communicator()));
  }


  template <int dim>
  typename ParticleGridTransfer<dim>::InternalWork
  ParticleGridTransfer<dim>::internal_force(const double      dt,
                                            const double      theta,
                                            const PointUpdate update,
                                            Grains           &grains,
                                            const GridForce   grid_force)
  {
    const bool commit   = update == PointUpdate::commit;
    const bool assemble = grid_force == GridForce::assemble;
    using PP            = PointProperties<dim>;
    std::vector<const double *>             velocity(grains.size());
    std::vector<const double *>             mass(grains.size());
    std::vector<double *>                   force(grains.size());
    std::vector<std::array<double *, dim>>  stress(grains.size());
    std::vector<const MaterialModel<dim> *> material(grains.size());
    std::vector<unsigned int>               n_state(grains.size());
    unsigned int                            max_state = 0;
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        material[g]  = materials[grain_material[g]].get();
        n_state[g]   = material[g]->n_state_variables();
        max_state    = std::max(max_state, n_state[g]);
        velocity[g]  = grains[g]->new_velocity().begin();
        mass[g]      = grains[g]->mass().begin();
        force[g]     = grains[g]->force().begin();
        stress[g][0] = nullptr;
        if (!assemble)
          continue;
        grains[g]->force() = 0;
        if (grains[g]->has_stress())
          for (unsigned int d = 0; d < dim; ++d)
            {
              grains[g]->stress_row(d) = 0;
              stress[g][d]             = grains[g]->stress_row(d).begin();
            }
      }

    InternalWork work;
    // The state at level 1 of one point; the points keep level 0 unless
    // the step commits.
    std::vector<double> new_state(max_state);
    std::string         failure;
    Tensor<1, dim>      adjusted[n_nodes];
    visit_cache([&](const auto &cache) {
      for (const auto &c : cache)
        {
          double               *q = c.properties;
          const Tensor<1, dim> *grad =
            point_gradients(c, mass[c.grain], adjusted);
          const SymmetricTensor<2, dim> de =
            dt * strain_rate(c, grad, velocity[c.grain]); // Eqs. (38), (46)
          const double V0 = q[PP::volume];
          const double V1 = V0 * (1. + trace(de)); // (39)
          work.min_volume_ratio =
            std::min(work.min_volume_ratio, 1. + trace(de));
          const SymmetricTensor<2, dim> sigma0 = PP::get_tensor(q, PP::stress);
          const ArrayView<double> state1(new_state.data(), n_state[c.grain]);
          const StressUpdate<dim> update =
            material[c.grain]->update(sigma0,
                                      PP::get_state(q, n_state[c.grain]),
                                      de,
                                      dt,
                                      theta,
                                      state1); // (40)
          const SymmetricTensor<2, dim> &sigma1  = update.stress;
          const bool                     centred = theta < 1;
          const double V = centred ? theta * V1 + (1 - theta) * V0 : V1;
          const SymmetricTensor<2, dim> sigma =
            centred ? theta * sigma1 + (1 - theta) * sigma0 : sigma1;
          if (commit && !(V1 > 0) && failure.empty())
            {
              std::ostringstream message;
              message << "A material point of grain " << c.grain + 1
                      << " was compressed to the volume " << V1 << " (V/V0 = "
                      << V1 * material[c.grain]->density() / q[PP::mass]
                      << ") by a strain increment of trace " << trace(de)
                      << " in a step of " << dt
                      << " s (Eq. (39)): the material is compressed far beyond "
                         "the range of the small-strain model. Lower the "
                         "impact speed or 'Time integration/Maximum strain "
                         "increment', or refine the grid.";
              failure = message.str();
            }
          if (commit)
            {
              const MaterialModel<dim> &model = *material[c.grain];
              work.strain_energy_change -=
                V0 *
                model.strain_energy_density(PP::get_tensor(q, PP::strain),
                                            sigma0,
                                            PP::get_state(q, n_state[c.grain]));
              q[PP::volume] = V1;
              PP::set_tensor(q, PP::stress, sigma1);
              PP::set_tensor(q, PP::strain, PP::get_tensor(q, PP::strain) + de);
              std::copy(state1.begin(), state1.end(), q + PP::state);
              work.strain_energy_change +=
                V1 *
                model.strain_energy_density(PP::get_tensor(q, PP::strain),
                                            sigma1,
                                            PP::get_state(q, n_state[c.grain]));
              work.elastic_stress_work += V * update.elastic_stress_work;
              work.plastic_dissipation += V * update.plastic_work;
            }

          if (!assemble)
            continue;
          // First term of Eqs. (41), (47): -sum_p grad_pi . sigma_p V_p.
          double *f = force[c.grain];
          for (unsigned int k = 0; k < c.n_point_nodes; ++k)
            {
              const Tensor<1, dim> f_k = -V * (sigma * grad[k]);
              for (unsigned int d = 0; d < dim; ++d)
                f[c.dofs[k * dim + d]] += f_k[d];
            }
          if (stress[c.grain][0])
            for (unsigned int k = 0; k < c.n_point_nodes; ++k)
              for (unsigned int d = 0; d < dim; ++d)
                for (unsigned int e = 0; e < dim; ++e)
                  stress[c.grain][d][c.dofs[k * dim + e]] +=
                    q[PP::mass] * c.shape_value[k] * sigma[d][e];
        }
    });

    if (commit)
      collective_check(failure, grid.triangulation().get_communicator());
    if (!assemble)
      return work;
    ++n_assembled_forces;
    for (auto &grain : grains)
      {
        grain->assemble(grain->force());
        if (grain->has_stress())
          for (unsigned int d = 0; d < dim; ++d)
            grain->assemble(grain->stress_row(d));
      }
    return work;
  }


  template <int dim>
  unsigned long
  ParticleGridTransfer<dim>::assembled_force_count() const
  {
    return n_assembled_forces;
  }


  template <int dim>
  void
  ParticleGridTransfer<dim>::for_each_point(
    const Grains                              &grains,
    const std::function<void(unsigned int,
                             const std::array<unsigned int, dim> &,
                             const Point<dim> &,
                             const double *)> &f) const
  {
    // DoF 0 of a cell is the first component at its vertex 0, the lowest.
    visit_cache([&](const auto &cache) {
      for (const auto &c : cache)
        f(c.grain,
          grains[c.grain]->dof_node_index(
            grains[c.grain]->cell_dofs(c.cell)[0]),
          c.xi,
          c.properties);
    });
  }


  template <int dim>
  const MaterialModel<dim> &
  ParticleGridTransfer<dim>::material(const unsigned int grain) const
  {
    return *materials[grain_material[grain]];
  }


  template <int dim>
  typename ParticleGridTransfer<dim>::TransferEnergy
  ParticleGridTransfer<dim>::grid_to_particles(
    const double                                      dt,
    const double                                      theta,
    const Grains                                     &grains,
    const std::vector<std::optional<Tensor<1, dim>>> &rigid_velocity)
  {
    using PP = PointProperties<dim>;
    std::vector<const double *> v0(grains.size()), v1(grains.size());
    for (unsigned int g = 0; g < grains.size(); ++g)
      {
        v0[g] = grains[g]->velocity().begin();
        v1[g] = grains[g]->new_velocity().begin();
      }

    TransferEnergy energy;
    energy.mass_displacement.resize(grains.size());
    auto       &handler = points.handler();
    std::string failure;
    visit_cache([&](const auto &cache) {
      unsigned int j = 0;
      for (auto particle = handler.begin(); particle != handler.end();
           ++particle, ++j)
        {
          const auto    &c = cache[j];
          Tensor<1, dim> dv, x_velocity;
          double         nodal_dv_square = 0;
          for (unsigned int k = 0; k < c.n_point_nodes; ++k)
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int i    = c.dofs[k * dim + d];
                const double       dv_i = v1[c.grain][i] - v0[c.grain][i];
                const double       v_i  = theta == 1 ? v1[c.grain][i] :
                                                       theta * v1[c.grain][i] +
                                                  (1 - theta) * v0[c.grain][i];
                dv[d] += c.shape_value[k] * dv_i;
                x_velocity[d] += c.shape_value[k] * v_i;
                nodal_dv_square += c.shape_value[k] * dv_i * dv_i;
              }
          const bool rigid =
            !rigid_velocity.empty() && rigid_velocity[c.grain].has_value();
          if (rigid)
            x_velocity = *rigid_velocity[c.grain];
          if (!std::isfinite(dv.norm_square() + x_velocity.norm_square()) &&
              failure.empty())
            {
              std::ostringstream where;
              where << "The time step became unstable: a material point of "
                       "grain "
                    << c.grain + 1 << " at (" << particle->get_location()
                    << ") took a non-finite velocity from the grid. Lower "
                       "'Time integration/CFL number' or 'Maximum strain "
                       "increment'.";
              failure = where.str();
            }
          const Point<dim>   x    = particle->get_location() + dt * x_velocity;
          const unsigned int side = grid.side_beyond(x);
          if (side != numbers::invalid_unsigned_int && wall_sides[side] &&
              failure.empty())
            {
              const std::string name =
                parameters::Boundary<dim>::side_name(side);
              std::ostringstream where;
              where << "A material point of grain " << c.grain + 1 << " at ("
                    << particle->get_location() << ") moving at "
                    << x_velocity.norm() << " m/s would cross the " << name
                    << " wall ('Boundary/" << name << "') in a step of " << dt
                    << " s: the wall contact did not stop it. Lower 'Time "
                       "integration/CFL number' (a point moves at most alpha "
                       "cells per step) or the speed of the grain or wall.";
              failure = where.str();
            }
          const double m_p = c.properties[PP::mass];
          // A rigid grain's kinetic energy change is its driver's work
          // (driven_grain_work), with no theta term of Eq. (85).
          if (!rigid)
            energy.grid_velocity_change += m_p * nodal_dv_square;
          // Eq. (84), with the sign that makes it a dissipated energy.
          energy.lumped_mass_decrement +=
            0.5 * m_p * (nodal_dv_square - dv.norm_square());
          for (unsigned int d = 0; d < dim; ++d)
            c.properties[PP::velocity + d] += dv[d]; // Eq. (43)
          particle->set_location(grid.wrap(x));      // Eq. (42)
          energy.mass_displacement[c.grain] += m_p * dt * x_velocity;
        }
    });
    // Stop on every rank, with the output so far, rather than drop the
    // point silently.
    collective_check(failure, grid.triangulation().get_communicator());
    points.sort_into_cells();
    return energy;
  }


  template class ParticleGridTransfer<2>;
  template class ParticleGridTransfer<3>;
} // namespace gmpm
