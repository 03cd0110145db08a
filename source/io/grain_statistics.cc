#include <gmpm/io/grain_statistics.h>
#include <gmpm/io/tensor_names.h>

namespace gmpm
{
  namespace
  {
    const char *axis[] = {"x", "y", "z"};

    template <int dim>
    Statistics
    grain_entries()
    {
      Statistics entries;
      entries.declare("step", "", "time step number n");
      entries.declare("time", "s", "simulated time t^n");
      entries.declare("grain", "", "grain number, from 1 as in Grains/Grain N");
      entries.declare("mass", "kg; kg/m in 2D", "M = sum_p m_p");
      for (unsigned int d = 0; d < dim; ++d)
        entries.declare(std::string("center_of_mass_") + axis[d],
                        "m",
                        "x_c = sum_p m_p x_p / M");
      for (unsigned int d = 0; d < dim; ++d)
        entries.declare(std::string("velocity_") + axis[d],
                        "m/s",
                        "sum_p m_p v_p / M");
      if (dim == 2)
        {
          entries.declare("angular_momentum",
                          "kg m^2/s per m",
                          "L = sum_p m_p (x_p - x_c) x v_p, about the centre "
                          "of mass, counter-clockwise positive");
          entries.declare("moment_of_inertia",
                          "kg m",
                          "I = sum_p m_p |x_p - x_c|^2 about the centre of "
                          "mass");
          entries.declare("angular_velocity",
                          "rad/s",
                          "L / I, counter-clockwise positive");
        }
      else
        for (unsigned int d = 0; d < dim; ++d)
          entries.declare(std::string("angular_momentum_") + axis[d],
                          "kg m^2/s",
                          "L = sum_p m_p (x_p - x_c) x v_p about the centre "
                          "of mass");
      entries.declare("volume", "m^3; m^2 in 2D", "V = sum_p V_p");
      for (const std::string &name :
           symmetric_tensor_names<dim>("mean_stress_"))
        entries.declare(name,
                        "Pa",
                        "sum_p V_p sigma_p / V, compression negative");
      for (unsigned int d = 0; d < dim; ++d)
        entries.declare(std::string("contact_force_") + axis[d],
                        "N; N/m in 2D",
                        "mean force of the contact corrections since the "
                        "previous row (their impulse over the elapsed "
                        "time); for a driven grain the reaction of the "
                        "grains it pushes");
      for (unsigned int d = 0; d < dim; ++d)
        entries.declare(std::string("wall_force_") + axis[d],
                        "N; N/m in 2D",
                        "mean force of the wall corrections since the "
                        "previous row");
      return entries;
    }
  } // namespace


  template <int dim>
  GrainStatistics<dim>::GrainStatistics(
    const std::string                &filename,
    const unsigned int                precision,
    const MPI_Comm                    communicator,
    const std::optional<unsigned int> continue_after_step)
    : row(grain_entries<dim>())
    , file(filename,
           row,
           precision,
           communicator,
           "gmpm grain statistics: one row per grain and recorded step "
           "(positions as wrapped by periodic sides)",
           continue_after_step)
  {}


  template <int dim>
  void
  GrainStatistics<dim>::write(const unsigned int                     step,
                              const double                           time,
                              const std::vector<GrainMotion<dim>>   &motion,
                              const typename GrainForces<dim>::Mean &forces)
  {
    AssertThrow(forces.contact.size() == motion.size() &&
                  forces.wall.size() == motion.size(),
                ExcInternalError());
    for (unsigned int g = 0; g < motion.size(); ++g)
      {
        const GrainMotion<dim> &m = motion[g];
        row.clear();
        row.set("step", step);
        row.set("time", time);
        row.set("grain", g + 1);
        row.set("mass", m.mass);
        for (unsigned int d = 0; d < dim; ++d)
          {
            row.set(std::string("center_of_mass_") + axis[d],
                    m.centre_of_mass[d]);
            row.set(std::string("velocity_") + axis[d], m.velocity()[d]);
          }
        if (dim == 2)
          {
            row.set("angular_momentum", m.angular_momentum[0]);
            row.set("moment_of_inertia", m.moment_of_inertia);
            row.set("angular_velocity",
                    m.moment_of_inertia > 0 ?
                      m.angular_momentum[0] / m.moment_of_inertia :
                      0.);
          }
        else
          for (unsigned int d = 0; d < GrainMotion<dim>::n_angular; ++d)
            row.set(std::string("angular_momentum_") + axis[d],
                    m.angular_momentum[d]);
        row.set("volume", m.volume);
        const std::vector<std::string> stress =
          symmetric_tensor_names<dim>("mean_stress_");
        for (unsigned int k = 0; k < stress.size(); ++k)
          row.set(stress[k], m.mean_stress.access_raw_entry(k));
        for (unsigned int d = 0; d < dim; ++d)
          {
            row.set(std::string("contact_force_") + axis[d],
                    forces.contact[g][d]);
            row.set(std::string("wall_force_") + axis[d], forces.wall[g][d]);
          }
        file.write_row(row);
      }
  }


  template class GrainStatistics<2>;
  template class GrainStatistics<3>;
} // namespace gmpm
