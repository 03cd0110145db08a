#include <gmpm/parameters/input_file.h>
#include <gmpm/parameters/pattern_tools.h>
#include <gmpm/parameters/run_parameters.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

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


      /** Physical memory of this machine (bytes). */
      double
      physical_memory()
      {
        return double(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
      }
    } // namespace


    FileLayout
    FileLayout::read(const std::string &filename)
    {
      check_input_file(filename);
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
      require(layout.n_materials <= max_materials,
              "Materials/Number of materials",
              prm.get("Number of materials"),
              "at most " + std::to_string(max_materials) +
                " materials can be listed.");
      prm.leave_subsection();
      prm.enter_subsection("Grains");
      layout.n_grains = prm.get_integer("Number of grains");
      // Each listed grain declares a subsection of entries: 65537 of them
      // took minutes before the file was even read.
      constexpr unsigned int max_listed_grains = 10000;
      require(layout.n_grains <= max_listed_grains,
              "Grains/Number of grains",
              prm.get("Number of grains"),
              "at most " + std::to_string(max_listed_grains) +
                " grains can be listed one by one ('Grain N' subsections); "
                "give more (up to " +
                std::to_string(max_grains) +
                ") as a 'Grain set' (a file or a packing).");
      prm.leave_subsection();
      return layout;
    }


    template <int dim>
    void
    RunParameters<dim>::declare_parameters(ParameterHandler &prm,
                                           const FileLayout &layout)
    {
      declare_dimension(prm);
      prm.declare_entry(
        "Memory limit",
        "0",
        Patterns::Double(0),
        "A scene whose estimated memory (about 1.6 kB per grid cell and 0.8 "
        "kB per material point in 2D, twice that in 3D, measured on one "
        "rank) exceeds this many GiB is refused before anything is "
        "allocated; 0 means the physical memory of the machine. For a run "
        "over several machines give their total.");
      Geometry<dim>::declare_parameters(prm);
      Materials::declare_parameters(prm, layout.n_materials);
      Grains<dim>::declare_parameters(prm, layout.n_grains);
      TimeIntegration<dim>::declare_parameters(prm);
      ImplicitSolver::declare_parameters(prm);
      Boundary<dim>::declare_parameters(prm);
      Contact::declare_parameters(prm);
      Output::declare_parameters(prm);
      StressDiagnostics::declare_parameters(prm);
      Checkpoint::declare_parameters(prm);
    }


    template <int dim>
    void
    RunParameters<dim>::parse_parameters(ParameterHandler  &prm,
                                         const std::string &filename)
    {
      memory_limit = prm.get_double("Memory limit");
      geometry.parse_parameters(prm);
      materials.parse_parameters(prm);
      grains.parse_parameters(prm);
      time.parse_parameters(prm);
      implicit_solver.parse_parameters(prm);
      boundary.parse_parameters(prm);
      contact.parse_parameters(prm);
      output.parse_parameters(prm, filename);
      stress_diagnostics.parse_parameters(prm);
      checkpoint.parse_parameters(prm);
      check_consistency();
      check_memory();
    }


    template <int dim>
    void
    RunParameters<dim>::check_memory() const
    {
      double cells = 1, cell_volume = 1;
      for (unsigned int d = 0; d < dim; ++d)
        {
          cells *= geometry.n_cells[d];
          cell_volume *= (geometry.upper_corner[d] - geometry.lower_corner[d]) /
                         geometry.n_cells[d];
        }
      // Points: k^dim per cell of each grain's bounding box (an upper bound).
      const double per_cell = std::pow(double(grains.points_per_cell), dim);
      double       points   = 0;
      for (const Grain<dim> &grain : grains.grains)
        {
          const auto box    = grain.bounding_box();
          double     volume = 1;
          for (unsigned int d = 0; d < dim; ++d)
            volume *= box.second[d] - box.first[d];
          points += std::ceil(volume / cell_volume) * per_cell;
        }
      const double scale      = dim == 2 ? 1 : 2;
      const double cell_bytes = scale * 1600 * cells;
      // uGIMP caches 3^dim instead of 2^dim shape values and gradients per
      // point, and the point's own DoFs.
      const double gimp_bytes =
        geometry.shape_functions == ShapeFunctions::uniform_gimp ?
          (std::pow(3., dim) - std::pow(2., dim)) * 8 * (1 + dim) +
            std::pow(3., dim) * dim * 4 :
          0;
      const double point_bytes = (scale * 800 + gimp_bytes) * points;
      const double bytes =
        cell_bytes + point_bytes + 16. * stress_diagnostics.histogram_bins;
      const double limit =
        memory_limit > 0 ? memory_limit * (1 << 30) : physical_memory();
      std::ostringstream estimate;
      estimate << "the scene needs about " << bytes / (1 << 30) << " GiB ("
               << cells << " cells, up to " << points
               << " material points), more than 'Memory limit' = "
               << limit / (1 << 30)
               << " GiB (0: the machine's memory). Use fewer cells or points "
                  "per cell, or raise the limit.";
      const bool cells_dominate = cell_bytes >= point_bytes;
      require(bytes <= limit,
              cells_dominate ? "Geometry/Number of cells" :
                               "Grains/Points per cell",
              cells_dominate ? to_text(cells) :
                               std::to_string(grains.points_per_cell),
              estimate.str());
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
      std::ostringstream flat;
      prm.print_parameters(flat, ParameterHandler::OutputStyle::ShortPRM);
      text = flat.str();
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
      for (unsigned int d = 0; d < dim; ++d)
        require(!periodic[d] ||
                  geometry.shape_functions != ShapeFunctions::uniform_gimp,
                "Geometry/Shape functions",
                "uGIMP",
                "is not implemented across periodic sides ('Boundary/" +
                  Boundary<dim>::side_name(2 * d) +
                  "' is periodic); use linear shape functions.");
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


    namespace
    {
      /** Subsection/Name -> value of a ShortPRM text. */
      std::map<std::string, std::string>
      entries_of(const std::string &text)
      {
        std::map<std::string, std::string> entries;
        std::vector<std::string>           path;
        std::istringstream                 in(text);
        std::string                        line;
        const auto                         trim = [](const std::string &s) {
          const auto first = s.find_first_not_of(" \t");
          const auto last  = s.find_last_not_of(" \t");
          return first == std::string::npos ? std::string() :
                                                                      s.substr(first, last - first + 1);
        };
        while (std::getline(in, line))
          {
            line = trim(line);
            if (line.rfind("subsection ", 0) == 0)
              path.push_back(trim(line.substr(11)));
            else if (line == "end" && !path.empty())
              path.pop_back();
            else if (line.rfind("set ", 0) == 0)
              {
                const auto  equal = line.find('=');
                std::string name;
                for (const std::string &p : path)
                  name += p + "/";
                name += trim(line.substr(4, equal - 4));
                entries[name] = trim(line.substr(equal + 1));
              }
          }
        return entries;
      }
    } // namespace


    std::vector<std::string>
    parameter_differences(const std::string &before, const std::string &after)
    {
      const auto               a = entries_of(before), b = entries_of(after);
      std::vector<std::string> differences;
      const auto value = [](const std::map<std::string, std::string> &m,
                            const std::string                        &name) {
        const auto e = m.find(name);
        return e == m.end() ? std::string("(none)") : e->second;
      };
      std::set<std::string> names;
      for (const auto &e : a)
        names.insert(e.first);
      for (const auto &e : b)
        names.insert(e.first);
      for (const std::string &name : names)
        if (value(a, name) != value(b, name))
          differences.push_back(name + ": " + value(a, name) + " -> " +
                                value(b, name));
      return differences;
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
