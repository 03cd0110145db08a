#include <gmpm/io/grain_statistics.h>

namespace gmpm
{
  namespace
  {
    std::vector<StatisticsFile::Column>
    grain_columns(const unsigned int dim)
    {
      const char                         *axis[]  = {"x", "y", "z"};
      std::vector<StatisticsFile::Column> columns = {
        {"step", "time step number n"},
        {"time", "simulated time t^n (s)"},
        {"grain", "grain number, from 1 as in Grains/Grain N"},
        {"mass", "M = sum_p m_p (kg; kg/m in 2D)"}};
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back({std::string("center_of_mass_") + axis[d],
                           "x_c = sum_p m_p x_p / M (m)"});
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(
          {std::string("velocity_") + axis[d], "sum_p m_p v_p / M (m/s)"});
      if (dim == 2)
        {
          columns.push_back({"angular_momentum",
                             "L = sum_p m_p (x_p - x_c) x v_p, about the "
                             "centre of mass, counter-clockwise positive "
                             "(kg m^2/s per m)"});
          columns.push_back(
            {"moment_of_inertia",
             "I = sum_p m_p |x_p - x_c|^2 about the centre of mass (kg m)"});
          columns.push_back(
            {"angular_velocity", "L / I, counter-clockwise positive (rad/s)"});
        }
      else
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back({std::string("angular_momentum_") + axis[d],
                             "L = sum_p m_p (x_p - x_c) x v_p about the "
                             "centre of mass (kg m^2/s)"});
      return columns;
    }
  } // namespace


  template <int dim>
  GrainStatistics<dim>::GrainStatistics(const std::string &filename,
                                        const unsigned int precision,
                                        const MPI_Comm     communicator)
    : file(filename,
           grain_columns(dim),
           precision,
           communicator,
           "gmpm grain statistics: one row per grain and recorded step "
           "(positions as wrapped by periodic sides)")
  {}


  template <int dim>
  void
  GrainStatistics<dim>::write(const unsigned int                   step,
                              const double                         time,
                              const std::vector<GrainMotion<dim>> &motion)
  {
    for (unsigned int g = 0; g < motion.size(); ++g)
      {
        const GrainMotion<dim> &m   = motion[g];
        std::vector<double>     row = {double(step), time, g + 1., m.mass};
        for (unsigned int d = 0; d < dim; ++d)
          row.push_back(m.centre_of_mass[d]);
        for (unsigned int d = 0; d < dim; ++d)
          row.push_back(m.velocity()[d]);
        for (unsigned int d = 0; d < GrainMotion<dim>::n_angular; ++d)
          row.push_back(m.angular_momentum[d]);
        if (dim == 2)
          {
            row.push_back(m.moment_of_inertia);
            row.push_back(m.moment_of_inertia > 0 ?
                            m.angular_momentum[0] / m.moment_of_inertia :
                            0.);
          }
        file.write_row(row);
      }
  }


  template class GrainStatistics<2>;
  template class GrainStatistics<3>;
} // namespace gmpm
