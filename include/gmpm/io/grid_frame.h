#ifndef gmpm_io_grid_frame_h
#define gmpm_io_grid_frame_h

#include <gmpm/fields/grid_nodes.h>
#include <gmpm/io/frame_series.h>

namespace gmpm
{
  /**
   * Write the grid fields of @p nodes (which must hold the sum over grains,
   * GridNodes::sum_grains) as the next frame of @p series: nodal mass and
   * centre-of-mass velocity, Eq. (50), on the locally owned cells.
   */
  template <int dim>
  void
  write_grid_frame(const GridNodes<dim> &nodes,
                   FrameSeries          &series,
                   const double          time);
} // namespace gmpm

#endif
