#ifndef gmpm_solvers_weighted_jacobi_h
#define gmpm_solvers_weighted_jacobi_h

#include <vector>

namespace gmpm
{
  namespace solvers
  {
    /**
     * @p sweeps sweeps of weighted Jacobi, Eq. (112), from @p y:
     * y^s = y^s-1 + w D^-1 (V - M y^s-1), with the product M z given by
     * @p M(z, Mz).
     */
    template <typename Product>
    void
    weighted_jacobi_sweeps(const std::vector<double> &V,
                           const std::vector<double> &D,
                           const double               w,
                           const unsigned int         sweeps,
                           const Product             &M,
                           std::vector<double>       &y)
    {
      std::vector<double> My;
      for (unsigned int s = 0; s < sweeps; ++s)
        {
          M(y, My);
          for (unsigned int i = 0; i < V.size(); ++i)
            y[i] += w * (V[i] - My[i]) / D[i];
        }
    }


    /**
     * @p sweeps >= 1 sweeps of weighted Jacobi, Eq. (112), from y^0 = 0 (the
     * first without a product: y^1 = w D^-1 V).
     */
    template <typename Product>
    std::vector<double>
    weighted_jacobi(const std::vector<double> &V,
                    const std::vector<double> &D,
                    const double               w,
                    const unsigned int         sweeps,
                    const Product             &M)
    {
      std::vector<double> y(V.size());
      for (unsigned int i = 0; i < V.size(); ++i)
        y[i] = w * V[i] / D[i];
      weighted_jacobi_sweeps(V, D, w, sweeps - 1, M, y);
      return y;
    }
  } // namespace solvers
} // namespace gmpm

#endif
