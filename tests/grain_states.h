#ifndef gmpm_tests_grain_states_h
#define gmpm_tests_grain_states_h

// Per-grain totals over all ranks, from the material points of a run.

#include <gmpm/particles/point_properties.h>
#include <gmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests.h"

template <int dim>
struct GrainState
{
  double            mass = 0;
  Tensor<1, dim>    centroid;
  Tensor<1, dim>    momentum;
  unsigned long int n_points = 0;
};

/** Mass, centroid, momentum and number of points of each of @p n grains. */
template <int dim>
std::vector<GrainState<dim>>
grain_states(const gmpm::Simulator<dim> &simulator, const unsigned int n)
{
  using PP                      = gmpm::PointProperties<dim>;
  const unsigned int  per_grain = 2 + 2 * dim;
  std::vector<double> local(n * per_grain, 0.);
  for (const auto &p : simulator.material_points().handler())
    {
      const double *q = p.get_properties().data();
      double *s = &local[per_grain * static_cast<unsigned int>(q[PP::grain])];
      s[0] += q[PP::mass];
      s[1] += 1;
      for (unsigned int d = 0; d < dim; ++d)
        {
          s[2 + d] += q[PP::mass] * p.get_location()[d];
          s[2 + dim + d] += q[PP::mass] * q[PP::velocity + d];
        }
    }
  std::vector<double> sums(local.size());
  Utilities::MPI::sum(local, MPI_COMM_WORLD, sums);
  std::vector<GrainState<dim>> states(n);
  for (unsigned int g = 0; g < n; ++g)
    {
      const double *s    = &sums[per_grain * g];
      states[g].mass     = s[0];
      states[g].n_points = static_cast<unsigned long int>(s[1]);
      for (unsigned int d = 0; d < dim; ++d)
        {
          states[g].centroid[d] = s[2 + d] / s[0];
          states[g].momentum[d] = s[2 + dim + d];
        }
    }
  return states;
}

/** The data rows of a statistics file (on rank 0; empty elsewhere). */
inline std::vector<std::vector<double>>
read_statistics(const std::string &file)
{
  std::vector<std::vector<double>> rows;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return rows;
  std::ifstream in(file);
  std::string   line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      {
        std::istringstream row(line);
        rows.emplace_back();
        double x;
        while (row >> x)
          rows.back().push_back(x);
      }
  return rows;
}

#endif
