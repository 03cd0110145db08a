#ifndef gmpm_parameters_run_parameters_h
#define gmpm_parameters_run_parameters_h

#include <gmpm/parameters/boundary.h>
#include <gmpm/parameters/checkpoint.h>
#include <gmpm/parameters/contact.h>
#include <gmpm/parameters/geometry.h>
#include <gmpm/parameters/grains.h>
#include <gmpm/parameters/implicit_solver.h>
#include <gmpm/parameters/materials.h>
#include <gmpm/parameters/output.h>
#include <gmpm/parameters/stress_diagnostics.h>
#include <gmpm/parameters/time_integration.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** The counts that decide which subsections a file declares. */
    struct FileLayout
    {
      unsigned int dimension;
      unsigned int n_materials;
      unsigned int n_grains;

      /** First pass over @p filename: read only the counts. */
      static FileLayout
      read(const std::string &filename);
    };

    /** Every subsection of a run, parsed and cross-checked. */
    template <int dim>
    struct RunParameters
    {
      Geometry<dim>        geometry;
      Materials            materials;
      Grains<dim>          grains;
      TimeIntegration<dim> time;
      ImplicitSolver       implicit_solver;
      Boundary<dim>        boundary;
      Contact              contact;
      Output               output;
      StressDiagnostics    stress_diagnostics;
      Checkpoint           checkpoint;
      /** Material index of every grain. */
      std::vector<unsigned int> grain_material;
      /** Every entry's value as read (ParameterHandler's ShortPRM style),
       *  kept in checkpoints. */
      std::string text;
      /** Refuse scenes estimated to need more memory (GiB; 0: physical). */
      double memory_limit;

      /** Declare every entry of a file with @p layout's counts. */
      static void
      declare_parameters(ParameterHandler &prm, const FileLayout &layout);
      void
      parse_parameters(ParameterHandler &prm, const std::string &filename);

      /** Declare, read strictly (unknown entries are errors), check. */
      void
      read(const std::string &filename);

    private:
      /** Checks that involve several subsections. */
      void
      check_consistency();
      /** Refuse a scene whose estimated memory exceeds memory_limit. */
      void
      check_memory() const;
    };

    /**
     * The entries whose values differ between two texts of
     * RunParameters::text, as "Subsection/Name: old -> new" (a missing entry
     * shows as "(none)").
     */
    std::vector<std::string>
    parameter_differences(const std::string &before, const std::string &after);

    /** Print every parameter with default and documentation (dim = 2). */
    void
    print_parameters(std::ostream &out);
  } // namespace parameters
} // namespace gmpm

#endif
