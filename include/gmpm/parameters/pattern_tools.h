#ifndef gmpm_parameters_pattern_tools_h
#define gmpm_parameters_pattern_tools_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <map>
#include <string>

namespace gmpm
{
  namespace parameters
  {
    using namespace dealii;

    /** Pattern of a comma separated list of exactly @p dim real numbers. */
    template <int dim>
    Patterns::List
    vector_pattern();

    /** The text "v, v" (@p value @p dim times) for a vector entry. */
    template <int dim>
    std::string
    vector_text(const std::string &value);

    /** Read an entry declared with vector_pattern<dim>(). */
    template <int dim>
    Tensor<1, dim>
    get_vector(const ParameterHandler &prm, const std::string &entry);

    /** Read an entry declared with vector_pattern<dim>() as a point. */
    template <int dim>
    Point<dim>
    get_point(const ParameterHandler &prm, const std::string &entry);

    /**
     * Throw an ExcMessage naming the parameter @p name and its @p value when
     * @p condition is false; @p requirement says what the value must satisfy.
     */
    void
    require(const bool         condition,
            const std::string &name,
            const std::string &value,
            const std::string &requirement);

    /** The constants known to the function entries of a .prm file (the
     *  velocity fields and velocities of time): pi. */
    std::map<std::string, double>
    function_constants();

    /** The value as text, for error messages. */
    std::string
    to_text(const double value);
  } // namespace parameters
} // namespace gmpm

#endif
