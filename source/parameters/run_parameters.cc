#include <gmpm/parameters/pattern_tools.h>
#include <gmpm/parameters/run_parameters.h>

#include <fstream>

namespace gmpm
{
  namespace parameters
  {
    namespace
    {
      void
      declare_dimension(ParameterHandler &prm)
      {
        prm.declare_entry("Dimension",
                          "2",
                          Patterns::Integer(2, 3),
                          "Space dimension of the run (2: plane strain; 3).");
      }


      void
      check_file_exists(const std::string &filename)
      {
        std::ifstream in(filename);
        AssertThrow(in.good(),
                    ExcMessage("Cannot open the parameter file <" + filename +
                               ">."));
      }
    } // namespace


    FileLayout
    FileLayout::read(const std::string &filename)
    {
      check_file_exists(filename);
      ParameterHandler prm;
      declare_dimension(prm);
      prm.enter_subsection("Materials");
      prm.declare_entry("Number of materials", "1", Patterns::Integer(1));
      prm.leave_subsection();
      prm.enter_subsection("Grains");
      prm.declare_entry("Number of grains", "1", Patterns::Integer(0));
      prm.leave_subsection();
      prm.parse_input(filename, "", true);

      FileLayout layout;
      layout.dimension = prm.get_integer("Dimension");
      prm.enter_subsection("Materials");
      layout.n_materials = prm.get_integer("Number of materials");
      prm.leave_subsection();
      prm.enter_subsection("Grains");
      layout.n_grains = prm.get_integer("Number of grains");
      prm.leave_subsection();
      return layout;
    }


    template <int dim>
    void
    RunParameters<dim>::declare_parameters(ParameterHandler &prm,
                                           const FileLayout &layout)
    {
      declare_dimension(prm);
      Geometry<dim>::declare_parameters(prm);
      Materials::declare_parameters(prm, layout.n_materials);
      Grains<dim>::declare_parameters(prm, layout.n_grains);
      TimeIntegration<dim>::declare_parameters(prm);
      ImplicitSolver::declare_parameters(prm);
      Boundary<dim>::declare_parameters(prm);
      Contact::declare_parameters(prm);
      Output::declare_parameters(prm);
      StressDiagnostics::declare_parameters(prm);
    }


    template <int dim>
    void
    RunParameters<dim>::parse_parameters(ParameterHandler  &prm,
                                         const std::string &filename)
    {
      geometry.parse_parameters(prm);
      materials.parse_parameters(prm);
      grains.parse_parameters(prm);
      time.parse_parameters(prm);
      implicit_solver.parse_parameters(prm);
      boundary.parse_parameters(prm);
      contact.parse_parameters(prm);
      output.parse_parameters(prm, filename);
      stress_diagnostics.parse_parameters(prm);
      check_consistency();
    }


    template <int dim>
    void
    RunParameters<dim>::read(const std::string &filename)
    {
      const FileLayout layout = FileLayout::read(filename);
      AssertThrow(layout.dimension == dim,
                  ExcMessage("Internal error: file of dimension " +
                             std::to_string(layout.dimension) +
                             " read as dimension " + std::to_string(dim)));
      ParameterHandler prm;
      declare_parameters(prm, layout);
      prm.parse_input(filename);
      parse_parameters(prm, filename);
    }


    template <int dim>
    void
    RunParameters<dim>::check_consistency()
    {
      const double tolerance =
        1e-12 * (geometry.upper_corner - geometry.lower_corner).norm();
      contact.resolve(materials);
      const std::array<bool, dim> periodic = boundary.periodic_directions();
      const Tensor<1, dim>        lengths =
        geometry.upper_corner - geometry.lower_corner;
      const std::vector<Tensor<1, dim>> shifts =
        periodic_shifts<dim>(lengths, periodic);
      grain_material.resize(grains.grains.size());
      for (unsigned int g = 0; g < grains.grains.size(); ++g)
        {
          const Grain<dim> &grain = grains.grains[g];
          const std::string path  = grains.path(g);
          grain_material[g] =
            materials.index(grain.material, path + "/Material");

          // Across a periodic side a grain continues on the other side.
          const auto box = grain.bounding_box();
          for (unsigned int d = 0; d < dim; ++d)
            if (periodic[d])
              require(box.second[d] - box.first[d] < lengths[d] &&
                        box.first[d] + box.second[d] >=
                          2 * geometry.lower_corner[d] &&
                        box.first[d] + box.second[d] <=
                          2 * geometry.upper_corner[d],
                      path,
                      grain.describe(),
                      "across a periodic direction the grain must be shorter "
                      "than the domain and its middle inside it.");
            else
              require(box.first[d] >= geometry.lower_corner[d] - tolerance &&
                        box.second[d] <= geometry.upper_corner[d] + tolerance,
                      path,
                      grain.describe(),
                      "the grain reaches outside the domain of Geometry.");
          for (unsigned int h = 0; h < g; ++h)
            for (const Tensor<1, dim> &shift : shifts)
              require(!grain.overlaps(grains.grains[h].shifted(shift)),
                      path,
                      grain.describe(),
                      "overlaps " + grains.path(h) + " (" +
                        grains.grains[h].describe() + ") at t = 0" +
                        (shift.norm() > 0 ? " across a periodic side." : "."));
        }
    }


    void
    print_parameters(std::ostream &out)
    {
      ParameterHandler prm;
      RunParameters<2>::declare_parameters(prm, FileLayout{2, 1, 1});
      prm.print_parameters(out, ParameterHandler::OutputStyle::PRM);
    }


    template struct RunParameters<2>;
    template struct RunParameters<3>;
  } // namespace parameters
} // namespace gmpm
