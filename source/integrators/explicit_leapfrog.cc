#include <gmpm/integrators/explicit_leapfrog.h>

namespace gmpm
{
  template <int dim>
  ExplicitLeapfrog<dim>::ExplicitLeapfrog(ParticleGridTransfer<dim> &transfer,
                                          const Walls<dim>          &walls,
                                          const Tensor<1, dim>      &gravity)
    : transfer(transfer)
    , walls(walls)
    , gravity(gravity)
  {}


  template <int dim>
  unsigned int
  ExplicitLeapfrog<dim>::step(const double dt, Grains &grains)
  {
    transfer.update_stress_and_internal_force(dt, grains);

    unsigned int n_wall_nodes = 0;
    for (auto &grain : grains)
      {
        const auto &m  = grain->mass();
        const auto &p  = grain->momentum();
        const auto &f  = grain->force();
        auto       &p1 = grain->new_momentum();
        // Eq. (47) in momentum form: no division by the nodal mass. Owned
        // DoFs are numbered node by node, components consecutively.
        for (unsigned int i = 0; i < m.locally_owned_size(); ++i)
          p1.local_element(i) =
            p.local_element(i) +
            dt * (f.local_element(i) + m.local_element(i) * gravity[i % dim]);
        n_wall_nodes += walls.apply(*grain, p1);
        p1.update_ghost_values();
        grain->velocity_from_momentum(p1, grain->new_velocity());
      }

    transfer.grid_to_particles(dt, grains);
    return n_wall_nodes;
  }


  template class ExplicitLeapfrog<2>;
  template class ExplicitLeapfrog<3>;
} // namespace gmpm
