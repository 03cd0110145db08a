#include <gmpm/contact/walls.h>

namespace gmpm
{
  template <int dim>
  unsigned int
  Walls<dim>::apply(const GrainField<dim>                      &grain,
                    LinearAlgebra::distributed::Vector<double> &momentum) const
  {
    const double wall_velocity = 0;
    unsigned int n_corrected   = 0;
    const auto  &mass          = grain.mass();
    for (const auto &wall : grain.wall_dofs())
      {
        // Outward normal of the wall side: -e_d (lower) or +e_d (upper).
        const double n        = (wall.side % 2 == 0) ? -1. : 1.;
        const double m        = mass.local_element(wall.dof);
        double      &p        = momentum.local_element(wall.dof);
        const double approach = n * (p - m * wall_velocity);
        if (approach > 0)
          {
            p -= n * approach; // Eq. (51)
            ++n_corrected;
          }
      }
    return n_corrected;
  }


  template class Walls<2>;
  template class Walls<3>;
} // namespace gmpm
