#ifndef gmpm_diagnostics_grain_forces_h
#define gmpm_diagnostics_grain_forces_h

#include <gmpm/integrators/time_integrator.h>

#include <deal.II/base/tensor.h>

#include <boost/serialization/vector.hpp>
#include <mpi.h>
#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The forces of the contact and wall corrections on each grain, as the
   * mean over a window of steps: the impulse of the corrections (the
   * ledgers' impulse) divided by the window's duration. For a driven grain
   * the contact force is the reaction of the grains it pushes: a piston's
   * load. Contact corrections conserve momentum at every node, Eq. (11), so
   * the contact forces of all grains sum to zero.
   */
  template <int dim>
  class GrainForces
  {
  public:
    /** Start the first window at time @p start (s). */
    GrainForces(const unsigned int n_grains, const double start);

    /** Add the impulses of one step (this rank's share). */
    void
    add(const StepReport &report);

    /** Add the impulses of @p other's window (another rank's, resuming a
     *  checkpoint on fewer ranks). */
    void
    add(const GrainForces &other);

    /** Mean forces on each grain (N; N/m in 2D). */
    struct Mean
    {
      std::vector<Tensor<1, dim>> contact;
      std::vector<Tensor<1, dim>> wall;
    };

    /**
     * The mean forces from the start of the window to @p time (zero for a
     * window of no duration), summed over ranks; then a new window starts
     * at @p time. Collective.
     */
    Mean
    take_mean(const double time, const MPI_Comm communicator);

    /** When the open window started (s). */
    double
    start() const;

    /** This rank's impulses in the open window (checkpoints). */
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &impulse;
    }

  private:
    const unsigned int n_grains;
    double             window_start;
    /** This rank's impulses in the window, grain g's component d at
     *  g * dim + d: grain contact, then walls. */
    std::vector<double> impulse;
  };
} // namespace gmpm

#endif
