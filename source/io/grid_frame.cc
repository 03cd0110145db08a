#include <gmpm/io/grid_frame.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

namespace gmpm
{
  namespace
  {
    /** The nodal mass is stored once per component; show it once. */
    template <int dim>
    class NodalMass : public DataPostprocessorScalar<dim>
    {
    public:
      NodalMass()
        : DataPostprocessorScalar<dim>("nodal_mass", update_values)
      {}

      void
      evaluate_vector_field(
        const DataPostprocessorInputs::Vector<dim> &inputs,
        std::vector<Vector<double>> &computed_quantities) const override
      {
        for (unsigned int q = 0; q < inputs.solution_values.size(); ++q)
          computed_quantities[q](0) = inputs.solution_values[q](0);
      }
    };
  } // namespace


  template <int dim>
  void
  write_grid_frame(const GridNodes<dim> &nodes,
                   FrameSeries          &series,
                   const double          time)
  {
    const auto           velocity = nodes.center_of_mass_velocity();
    const NodalMass<dim> nodal_mass;

    DataOut<dim> data_out;
    data_out.attach_dof_handler(nodes.dof_handler());
    data_out.add_data_vector(nodes.mass(), nodal_mass);
    data_out.add_data_vector(
      velocity,
      std::vector<std::string>(dim, "center_of_mass_velocity"),
      DataOut<dim>::type_dof_data,
      std::vector<DataComponentInterpretation::DataComponentInterpretation>(
        dim, DataComponentInterpretation::component_is_part_of_vector));
    data_out.build_patches();
    series.write_frame(data_out,
                       time,
                       {{"nodal_mass", dim == 2 ? "kg/m" : "kg"},
                        {"center_of_mass_velocity", "m/s"}});
  }


  template void
  write_grid_frame<2>(const GridNodes<2> &, FrameSeries &, const double);
  template void
  write_grid_frame<3>(const GridNodes<3> &, FrameSeries &, const double);
} // namespace gmpm
