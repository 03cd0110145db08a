#include <gmpm/parameters/pattern_tools.h>

#include <deal.II/base/numbers.h>
#include <deal.II/base/utilities.h>

#include <sstream>

namespace gmpm
{
  namespace parameters
  {
    template <int dim>
    Patterns::List
    vector_pattern()
    {
      return Patterns::List(Patterns::Double(), dim, dim, ",");
    }


    template <int dim>
    std::string
    vector_text(const std::string &value)
    {
      std::string text = value;
      for (unsigned int d = 1; d < dim; ++d)
        text += ", " + value;
      return text;
    }


    template <int dim>
    Tensor<1, dim>
    get_vector(const ParameterHandler &prm, const std::string &entry)
    {
      const std::vector<double> values = Utilities::string_to_double(
        Utilities::split_string_list(prm.get(entry), ','));
      AssertThrow(values.size() == dim,
                  ExcMessage("Entry <" + entry + "> = <" + prm.get(entry) +
                             "> must have " + std::to_string(dim) +
                             " components."));
      Tensor<1, dim> result;
      for (unsigned int d = 0; d < dim; ++d)
        result[d] = values[d];
      return result;
    }


    template <int dim>
    Point<dim>
    get_point(const ParameterHandler &prm, const std::string &entry)
    {
      return Point<dim>(get_vector<dim>(prm, entry));
    }


    void
    require(const bool         condition,
            const std::string &name,
            const std::string &value,
            const std::string &requirement)
    {
      AssertThrow(condition,
                  ExcMessage("Invalid parameter <" + name + "> = <" + value +
                             ">: " + requirement));
    }


    std::string
    to_text(const double value)
    {
      std::ostringstream s;
      s.precision(10);
      s << value;
      return s.str();
    }


    std::map<std::string, double>
    function_constants()
    {
      return {{"pi", numbers::PI}};
    }


    template Patterns::List
    vector_pattern<2>();
    template Patterns::List
    vector_pattern<3>();
    template std::string
    vector_text<2>(const std::string &);
    template std::string
    vector_text<3>(const std::string &);
    template Tensor<1, 2>
    get_vector<2>(const ParameterHandler &, const std::string &);
    template Tensor<1, 3>
    get_vector<3>(const ParameterHandler &, const std::string &);
    template Point<2>
    get_point<2>(const ParameterHandler &, const std::string &);
    template Point<3>
    get_point<3>(const ParameterHandler &, const std::string &);
  } // namespace parameters
} // namespace gmpm
