#include <gmpm/grains/packings.h>
#include <gmpm/parameters/grains.h>
#include <gmpm/parameters/pattern_tools.h>

#include <deal.II/base/function_parser.h>

#include <algorithm>
#include <cmath>

namespace gmpm
{
  namespace parameters
  {
    template <int dim>
    void
    Grain<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Shape",
                        "disk",
                        Patterns::Selection("disk|box|matrix"),
                        "Shape of the grain: a disk (a ball in 3D) given by "
                        "Center and Radius, an axis-aligned box given by "
                        "Lower corner and Upper corner, or a matrix: that box "
                        "minus every other grain, e.g. a binder holding the "
                        "grains (Section 2).");
      prm.declare_entry("Center",
                        vector_text<dim>("0.5"),
                        vector_pattern<dim>(),
                        "Centre of a disk grain (m).");
      prm.declare_entry("Radius",
                        "0.1",
                        Patterns::Double(),
                        "Radius of a disk grain (m), > 0.");
      prm.declare_entry("Lower corner",
                        vector_text<dim>("0"),
                        vector_pattern<dim>(),
                        "Lower corner of a box grain (m).");
      prm.declare_entry("Upper corner",
                        vector_text<dim>("0"),
                        vector_pattern<dim>(),
                        "Upper corner of a box grain (m).");
      prm.declare_entry("Material",
                        "grain",
                        Patterns::Anything(),
                        "Name of the grain's material (Materials/Material "
                        "N/Name).");
      prm.declare_entry("Velocity",
                        vector_text<dim>("0"),
                        vector_pattern<dim>(),
                        "Initial velocity of the grain (m/s).");
      prm.declare_entry("Velocity function",
                        "",
                        Patterns::Anything(),
                        "Empty: every point starts with 'Velocity'. "
                        "Otherwise the initial velocity field of the grain "
                        "(m/s): one function of the position x, y" +
                          std::string(dim == 3 ? ", z" : "") +
                          " (m) per component separated by ';' (muparser "
                          "syntax, pi known), e.g. '0.01*cos(pi*(x - "
                          "0.2)); 0' for a vibration mode or '-2*(y - 0.5); "
                          "2*(x - 0.5)' for a rotation at 2 rad/s about "
                          "(0.5, 0.5); 'Velocity' must then be left at 0.");
      prm.declare_entry(
        "Prescribed velocity",
        "",
        Patterns::Anything(),
        "Empty: a free, deformable grain. Otherwise the "
        "grain is a rigid body moving with this velocity "
        "(m/s), one function of the time t (s) per "
        "component separated by ';' (muparser syntax, pi "
        "known; e.g. '0; -10*min(t/1.2e-7, 1)'), e.g. a piston that loads "
        "other grains through contact; 'Velocity' is then "
        "ignored.");
    }


    template <int dim>
    void
    Grain<dim>::parse_parameters(ParameterHandler &prm, const std::string &path)
    {
      const std::string shape_name = prm.get("Shape");
      shape                        = shape_name == "disk" ? GrainShape::disk :
                                     shape_name == "box"  ? GrainShape::box :
                                                            GrainShape::matrix;
      center                       = get_point<dim>(prm, "Center");
      radius                       = prm.get_double("Radius");
      lower_corner                 = get_point<dim>(prm, "Lower corner");
      upper_corner                 = get_point<dim>(prm, "Upper corner");
      material                     = prm.get("Material");
      velocity                     = get_vector<dim>(prm, "Velocity");
      velocity_function            = prm.get("Velocity function");
      if (!velocity_function.empty())
        {
          require(velocity.norm() == 0,
                  path + "/Velocity",
                  prm.get("Velocity"),
                  "give either 'Velocity' or 'Velocity function', not "
                  "both.");
          try
            {
              velocity_field = std::make_shared<FunctionParser<dim>>(dim);
              velocity_field->initialize(
                FunctionParser<dim>::default_variable_names(),
                velocity_function,
                function_constants());
              const Point<dim> x =
                shape == GrainShape::disk ?
                  center :
                  lower_corner + 0.5 * (upper_corner - lower_corner);
              for (unsigned int d = 0; d < dim; ++d)
                AssertThrow(std::isfinite(initial_velocity(x)[d]),
                            ExcMessage("not finite"));
            }
          catch (...)
            {
              require(false,
                      path + "/Velocity function",
                      velocity_function,
                      "must be " + std::to_string(dim) + " functions of " +
                        (dim == 2 ? "x, y" : "x, y, z") +
                        " separated by ';', finite at the grain's "
                        "centre.");
            }
        }
      prescribed_velocity = prm.get("Prescribed velocity");
      if (!prescribed_velocity.empty())
        {
          try
            {
              FunctionParser<1> f(dim);
              f.initialize("t", prescribed_velocity, function_constants());
              for (unsigned int d = 0; d < dim; ++d)
                velocity[d] = f.value(Point<1>(0.), d);
            }
          catch (...)
            {
              require(false,
                      path + "/Prescribed velocity",
                      prescribed_velocity,
                      "must be " + std::to_string(dim) +
                        " functions of t separated by ';'.");
            }
        }
      if (shape == GrainShape::disk)
        require(radius > 0,
                path + "/Radius",
                prm.get("Radius"),
                "the radius of a disk must be > 0 m.");
      else
        for (unsigned int d = 0; d < dim; ++d)
          require(upper_corner[d] > lower_corner[d],
                  path + "/Upper corner",
                  prm.get("Upper corner"),
                  "each coordinate must exceed that of the lower corner (" +
                    prm.get("Lower corner") + ").");
    }


    template <int dim>
    Tensor<1, dim>
    Grain<dim>::initial_velocity(const Point<dim> &x) const
    {
      if (!velocity_field)
        return velocity;
      Tensor<1, dim> v;
      for (unsigned int d = 0; d < dim; ++d)
        v[d] = velocity_field->value(x, d);
      return v;
    }


    template <int dim>
    void
    Grains<dim>::declare_parameters(ParameterHandler  &prm,
                                    const unsigned int n_grains)
    {
      prm.enter_subsection("Grains");
      {
        prm.declare_entry("Number of grains",
                          "1",
                          Patterns::Integer(0),
                          "How many subsections 'Grain 1', 'Grain 2', ... "
                          "follow (0 with a 'Grain set').");
        prm.declare_entry("Points per cell",
                          "2",
                          Patterns::Integer(1, 100),
                          "k: each grain is seeded with the points of a "
                          "regular k x k (x k) sub-grid of every cell that "
                          "fall inside its shape; m_p = rho V_p; 1 <= k <= "
                          "100.");
        for (unsigned int g = 0; g < n_grains; ++g)
          {
            prm.enter_subsection("Grain " + std::to_string(g + 1));
            Grain<dim>::declare_parameters(prm);
            prm.leave_subsection();
          }
        GrainSet<dim>::declare_parameters(prm);
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    Grains<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Grains");
      {
        points_per_cell      = prm.get_integer("Points per cell");
        const unsigned int n = prm.get_integer("Number of grains");
        grains.resize(n);
        n_listed = n;
        for (unsigned int g = 0; g < n; ++g)
          {
            const std::string section = "Grain " + std::to_string(g + 1);
            prm.enter_subsection(section);
            grains[g].parse_parameters(prm, "Grains/" + section);
            prm.leave_subsection();
          }
        grain_set.parse_parameters(prm);
        const std::vector<Grain<dim>> set = grain_set.grains();
        grains.insert(grains.end(), set.begin(), set.end());
        require(!grains.empty(),
                "Grains/Number of grains",
                "0",
                "there must be grains: list some or define a 'Grain set'.");
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    GrainSet<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Grain set");
      {
        prm.declare_entry(
          "Type",
          "none",
          Patterns::Selection("none|file|hexagonal packing|random packing"),
          "Disks added after the listed grains: none; file = read from "
          "'File'; hexagonal packing = monodisperse rows of disks of "
          "'Radius' in the box, spacing 2 Radius + Gap, the first disk in "
          "the lower left corner (2D); random packing = sequential random "
          "addition of disks with radii uniform in [Minimum radius, Maximum "
          "radius] in the box, 'Gap' apart, until 'Number of disks' or 'Fill "
          "fraction' is reached.");
        prm.declare_entry("File",
                          "",
                          Patterns::Anything(),
                          "CSV file (path relative to the working directory), "
                          "one disk per line: x, y, radius, material, v_x, "
                          "v_y (m, m, m, name, m/s, m/s; in 3D x, y, z, "
                          "radius, material, v_x, v_y, v_z). Lines starting "
                          "with '#' and a header line are skipped.");
        prm.declare_entry("Lower corner",
                          vector_text<dim>("0"),
                          vector_pattern<dim>(),
                          "Lower corner of the box that holds a packing (m).");
        prm.declare_entry("Upper corner",
                          vector_text<dim>("1"),
                          vector_pattern<dim>(),
                          "Upper corner of the box that holds a packing (m).");
        prm.declare_entry("Radius",
                          "0.1",
                          Patterns::Double(0),
                          "Disk radius of a hexagonal packing (m).");
        prm.declare_entry("Hexagonal orientation",
                          "rows",
                          Patterns::Selection("rows|columns"),
                          "rows: rows of touching disks along x, every other "
                          "row shifted by a radius; columns: the same with "
                          "columns along y (e.g. for walls at the left and "
                          "right sides).");
        prm.declare_entry("Periodic rows",
                          "false",
                          Patterns::Bool(),
                          "Hexagonal packing for a periodic direction along "
                          "the rows (columns): each row wraps around the box, "
                          "holding (box length / spacing) disks, the shifted "
                          "rows' last disk centred on the lower side and "
                          "continuing across the periodic boundary. The box "
                          "length along the rows must be a multiple of 2 "
                          "Radius + Gap.");
        prm.declare_entry("Minimum radius",
                          "0.05",
                          Patterns::Double(0),
                          "Smallest disk radius of a random packing (m).");
        prm.declare_entry("Maximum radius",
                          "0.1",
                          Patterns::Double(0),
                          "Largest disk radius of a random packing (m).");
        prm.declare_entry("Number of disks",
                          "0",
                          Patterns::Integer(0),
                          "Random packing: stop at this many disks (0: stop "
                          "at the fill fraction only).");
        prm.declare_entry("Fill fraction",
                          "0",
                          Patterns::Double(0, 0.9),
                          "Random packing: stop when the disks cover this "
                          "fraction of the box (-) (0: stop at the number of "
                          "disks only).");
        prm.declare_entry("Seed",
                          "1",
                          Patterns::Integer(0),
                          "Seed of the random packing (std::mt19937): the "
                          "same seed gives the same packing.");
        prm.declare_entry("Gap",
                          "0",
                          Patterns::Double(0),
                          "Least distance between the surfaces of two disks "
                          "of a packing (m); 0: disks may touch.");
        prm.declare_entry("Material",
                          "grain",
                          Patterns::Anything(),
                          "Material of the packed disks (a name in "
                          "Materials; a CSV file names its own).");
        prm.declare_entry("Velocity",
                          vector_text<dim>("0"),
                          vector_pattern<dim>(),
                          "Initial velocity of the packed disks (m/s).");
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    GrainSet<dim>::parse_parameters(ParameterHandler &prm)
    {
      const std::string path = "Grains/Grain set/";
      prm.enter_subsection("Grain set");
      {
        const std::string t = prm.get("Type");
        type                = t == "none"              ? GrainSetType::none :
                              t == "file"              ? GrainSetType::file :
                              t == "hexagonal packing" ? GrainSetType::hexagonal_packing :
                                                         GrainSetType::random_packing;
        file                = prm.get("File");
        lower_corner        = get_point<dim>(prm, "Lower corner");
        upper_corner        = get_point<dim>(prm, "Upper corner");
        radius              = prm.get_double("Radius");
        columns             = prm.get("Hexagonal orientation") == "columns";
        periodic_rows       = prm.get_bool("Periodic rows");
        min_radius          = prm.get_double("Minimum radius");
        max_radius          = prm.get_double("Maximum radius");
        count               = prm.get_integer("Number of disks");
        fill                = prm.get_double("Fill fraction");
        seed                = prm.get_integer("Seed");
        gap                 = prm.get_double("Gap");
        material            = prm.get("Material");
        velocity            = get_vector<dim>(prm, "Velocity");
        if (type == GrainSetType::file)
          require(!file.empty(), path + "File", file, "must name a CSV file.");
        if (type == GrainSetType::hexagonal_packing ||
            type == GrainSetType::random_packing)
          for (unsigned int d = 0; d < dim; ++d)
            require(upper_corner[d] > lower_corner[d],
                    path + "Upper corner",
                    prm.get("Upper corner"),
                    "each coordinate must exceed that of the lower corner (" +
                      prm.get("Lower corner") + ").");
        if (type == GrainSetType::hexagonal_packing)
          {
            require(dim == 2, path + "Type", t, "is 2D only.");
            require(radius > 0,
                    path + "Radius",
                    to_text(radius),
                    "must be > 0.");
            const unsigned int along = columns ? 1 : 0;
            const double       cycles =
              (upper_corner[along] - lower_corner[along]) / (2 * radius + gap);
            // Rows sqrt(3) r apart of (length / (2 r + gap)) disks each.
            const double rows =
              (upper_corner[1 - along] - lower_corner[1 - along]) /
              (std::sqrt(3.) * radius + gap);
            require(cycles * rows <= max_grains,
                    path + "Radius",
                    to_text(radius),
                    "the packing would hold about " + to_text(cycles * rows) +
                      " disks, more than the " + std::to_string(max_grains) +
                      " grains a scene may have.");
            if (periodic_rows)
              require(std::abs(cycles - std::round(cycles)) < 1e-9 * cycles,
                      path + "Upper corner",
                      prm.get("Upper corner"),
                      "with periodic rows the box length along the rows must "
                      "be a multiple of 2 Radius + Gap (it is " +
                        to_text(cycles) + " times that).");
          }
        if (type == GrainSetType::random_packing)
          {
            require(min_radius > 0,
                    path + "Minimum radius",
                    to_text(min_radius),
                    "must be > 0.");
            require(max_radius >= min_radius,
                    path + "Maximum radius",
                    to_text(max_radius),
                    "must be >= the minimum radius.");
            require(count > 0 || fill > 0,
                    path + "Number of disks",
                    "0",
                    "a random packing needs a number of disks or a fill "
                    "fraction.");
            require(count <= max_grains,
                    path + "Number of disks",
                    std::to_string(count),
                    "a scene has at most " + std::to_string(max_grains) +
                      " grains.");
            double box_volume = 1;
            for (unsigned int d = 0; d < dim; ++d)
              box_volume *= upper_corner[d] - lower_corner[d];
            const double mean_disk =
              (dim == 2 ? M_PI : 4. * M_PI / 3.) *
              std::pow(0.5 * (min_radius + max_radius), dim);
            require(count > 0 || fill * box_volume / mean_disk <= max_grains,
                    path + "Fill fraction",
                    to_text(fill),
                    "the packing would hold about " +
                      to_text(fill * box_volume / mean_disk) +
                      " disks of the mean radius, more than the " +
                      std::to_string(max_grains) + " grains a scene may have.");
            for (unsigned int d = 0; d < dim; ++d)
              require(upper_corner[d] - lower_corner[d] > 2 * max_radius,
                      path + "Upper corner",
                      prm.get("Upper corner"),
                      "the box must be wider than a disk of the maximum "
                      "radius.");
          }
      }
      prm.leave_subsection();
    }


    template <int dim>
    std::vector<Grain<dim>>
    GrainSet<dim>::grains() const
    {
      std::vector<Disk<dim>> disks;
      if (type == GrainSetType::file)
        {
          disks = read_disks<dim>(file);
          require(disks.size() <= max_grains,
                  "Grains/Grain set/File",
                  file,
                  "the file lists " + std::to_string(disks.size()) +
                    " disks, more than the " + std::to_string(max_grains) +
                    " grains a scene may have.");
        }
      else if (type == GrainSetType::random_packing)
        disks = random_packing<dim>(lower_corner,
                                    upper_corner,
                                    min_radius,
                                    max_radius,
                                    count,
                                    fill,
                                    gap,
                                    seed);
      else if constexpr (dim == 2)
        {
          // parse_parameters() allows the hexagonal packing in 2D only.
          if (type == GrainSetType::hexagonal_packing)
            disks = hexagonal_packing(
              lower_corner, upper_corner, radius, gap, columns, periodic_rows);
        }

      std::vector<Grain<dim>> set(disks.size());
      for (unsigned int i = 0; i < disks.size(); ++i)
        {
          set[i].shape  = GrainShape::disk;
          set[i].center = disks[i].center;
          set[i].radius = disks[i].radius;
          set[i].material =
            disks[i].material.empty() ? material : disks[i].material;
          set[i].velocity =
            type == GrainSetType::file ? disks[i].velocity : velocity;
        }
      return set;
    }


    template <int dim>
    std::string
    Grains<dim>::path(const unsigned int g) const
    {
      return g < n_listed ?
               "Grains/Grain " + std::to_string(g + 1) :
               "Grains/Grain set, disk " + std::to_string(g - n_listed + 1);
    }


    template struct GrainSet<2>;
    template struct GrainSet<3>;
    template struct Grain<2>;
    template struct Grain<3>;
    template struct Grains<2>;
    template struct Grains<3>;
  } // namespace parameters
} // namespace gmpm
