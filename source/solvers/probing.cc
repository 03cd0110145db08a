#include <gmpm/solvers/nonlinear_system.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  namespace solvers
  {
    std::unique_ptr<CoarseLevels>
    NonlinearSystem::coarse_levels(const unsigned int)
    {
      return nullptr;
    }


    void
    NonlinearSystem::correction_jacobian(const std::vector<double> &,
                                         const double,
                                         const double,
                                         std::vector<MatrixEntry> &)
    {
      AssertThrow(false,
                  dealii::ExcMessage("Internal error: this system has no "
                                     "correction Jacobian."));
    }


    std::int64_t
    location_key(const NonlinearSystem::Location &l,
                 const NonlinearSystem::Lattice  &lattice)
    {
      std::int64_t k = l.block;
      for (unsigned int d = 0; d < 3; ++d)
        k = k * (lattice.n_cells[d] + 1) + l.node[d];
      return k * lattice.dim + l.component;
    }


    double
    finite_difference_step(const std::vector<double> &x,
                           const std::vector<double> &r,
                           const double               b,
                           const double               v_char,
                           const MPI_Comm             communicator)
    {
      double local[3] = {0, 0, double(x.size())};
      for (const double xi : x)
        local[0] += std::abs(xi);
      for (const double ri : r)
        local[1] += ri * ri;
      double global[3];
      dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(local, 3),
                                  communicator,
                                  dealii::ArrayView<double>(global, 3));
      if (global[1] == 0 || global[2] == 0)
        return 0;
      // Eq. (102), in the form whose step eps r is a velocity.
      return b * (global[0] / global[2] + v_char) / std::sqrt(global[1]);
    }


    void
    for_each_probe(
      NonlinearSystem           &system,
      const std::vector<double> &x,
      const std::vector<double> &F0,
      const double               b,
      const double               v_char,
      const MPI_Comm             communicator,
      const std::function<void(unsigned int, const std::vector<double> &)> &use)
    {
      const unsigned int  n = system.n_local_unknowns();
      std::vector<double> F(n), probe(n), shifted(n), D(n);
      for (unsigned int c = 0; c < system.n_colours(); ++c)
        {
          for (unsigned int i = 0; i < n; ++i)
            probe[i] = system.colour(i) == c ? 1. : 0.;
          const double eps =
            finite_difference_step(x, probe, b, v_char, communicator);
          if (eps == 0)
            continue;
          for (unsigned int i = 0; i < n; ++i)
            shifted[i] = x[i] + eps * probe[i];
          system.residual(shifted.data(),
                          F.data(),
                          system.preconditioned_residual());
          for (unsigned int i = 0; i < n; ++i)
            D[i] = (F[i] - F0[i]) / eps;
          use(c, D);
        }
    }


    std::vector<double>
    probe_diagonal(NonlinearSystem           &system,
                   const std::vector<double> &x,
                   const std::vector<double> &F0,
                   const double               b,
                   const double               v_char,
                   const MPI_Comm             communicator,
                   std::vector<bool>         *diagonal_only)
    {
      const unsigned int  n = system.n_local_unknowns();
      std::vector<double> diagonal(n, 0.), off_diagonal(n, 0.);
      for_each_probe(system,
                     x,
                     F0,
                     b,
                     v_char,
                     communicator,
                     [&](const unsigned int c, const std::vector<double> &D) {
                       // Eq. (115): D_a = M e_a, all unit vectors of colour
                       // c at once.
                       for (unsigned int i = 0; i < n; ++i)
                         if (system.colour(i) == c)
                           diagonal[i] = D[i];
                         else
                           off_diagonal[i] =
                             std::max(off_diagonal[i], std::abs(D[i]));
                     });
      if (diagonal_only)
        {
          diagonal_only->resize(n);
          for (unsigned int i = 0; i < n; ++i)
            (*diagonal_only)[i] =
              off_diagonal[i] <= 1e-12 * std::abs(diagonal[i]);
        }
      for (unsigned int i = 0; i < n; ++i)
        if (!(diagonal[i] > 0) || !std::isfinite(diagonal[i]))
          diagonal[i] = system.fallback_diagonal(i);
      return diagonal;
    }
  } // namespace solvers
} // namespace gmpm
