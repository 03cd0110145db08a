#include <gmpm/solvers/coarse_levels.h>
#include <gmpm/solvers/weighted_jacobi.h>

#include <algorithm>

namespace gmpm
{
  namespace solvers
  {
    std::vector<double>
    coarse_vcycle(const CoarseLevels        &levels,
                  const unsigned int         l,
                  const std::vector<double> &s,
                  const VCycleSmoothing     &smoothing)
    {
      const auto                 M = [&](const std::vector<double> &z,
                         std::vector<double> &Mz) { levels.vmult(l, z, Mz); };
      const std::vector<double> &D = levels.diagonal(l);
      const double               w =
        std::min(smoothing.weight, 1.8 / levels.max_eigenvalue(l));
      std::vector<double> y = weighted_jacobi(s, D, w, smoothing.sweeps, M);
      if (l < levels.n_levels())
        {
          std::vector<double> defect, coarse;
          M(y, defect);
          for (unsigned int i = 0; i < s.size(); ++i)
            defect[i] = s[i] - defect[i]; // Eq. (117)
          levels.restrict_defect(l + 1, defect, coarse);
          levels.prolongate(l + 1,
                            coarse_vcycle(levels, l + 1, coarse, smoothing),
                            y);
          if (smoothing.post_smoothing)
            weighted_jacobi_sweeps(s, D, w, smoothing.sweeps, M, y);
        }
      return y;
    }
  } // namespace solvers
} // namespace gmpm
