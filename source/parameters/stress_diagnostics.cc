#include <gmpm/parameters/pattern_tools.h>
#include <gmpm/parameters/stress_diagnostics.h>

#include <limits>

namespace gmpm
{
  namespace parameters
  {
    void
    StressDiagnostics::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Stress diagnostics");
      {
        prm.declare_entry("Fringe order",
                          "4",
                          Patterns::Double(),
                          "f_no of the photoelastic fringe value F_r = cos(2 "
                          "pi f_no (sigma_1 - sigma_2) / max(sigma_1 - "
                          "sigma_2)), Eq. (126), written as 'fringe' in the "
                          "particle VTU; > 0 (-).");
        prm.declare_entry("Histogram bins",
                          "50",
                          Patterns::Integer(1, 1000000),
                          "Number of equal bins of the histogram of the "
                          "in-plane principal stress difference sigma_1 - "
                          "sigma_2 (Fig. 15), weighted by point volume.");
        prm.declare_entry("Histogram maximum",
                          "4e8",
                          Patterns::Double(),
                          "Upper edge of the last histogram bin (Pa), > 0; "
                          "the bins cover [0, maximum], larger values are "
                          "counted in an overflow line.");
        prm.declare_entry("Accumulation start",
                          "0",
                          Patterns::Double(),
                          "The accumulated histogram sums the output frames "
                          "at times t with start <= t <= end (s), >= 0 (the "
                          "paper's Fig. 15 takes t > 10 us).");
        prm.declare_entry("Accumulation end",
                          "1e300",
                          Patterns::Double(),
                          "End of the accumulation window (s), >= start.");
        prm.declare_entry("Stress threshold",
                          "3e7",
                          Patterns::Double(),
                          "The statistics (with Output/Write stress "
                          "diagnostics) report the fraction of grain area "
                          "with sigma_1 - sigma_2 above this (Pa), >= 0 "
                          "(Fig. 15 discusses 30 MPa).");
      }
      prm.leave_subsection();
    }


    void
    StressDiagnostics::parse_parameters(ParameterHandler &prm)
    {
      const std::string path = "Stress diagnostics/";
      prm.enter_subsection("Stress diagnostics");
      {
        fringe_order       = prm.get_double("Fringe order");
        histogram_bins     = prm.get_integer("Histogram bins");
        histogram_maximum  = prm.get_double("Histogram maximum");
        accumulation_start = prm.get_double("Accumulation start");
        accumulation_end   = prm.get_double("Accumulation end");
        threshold          = prm.get_double("Stress threshold");
        require(fringe_order > 0,
                path + "Fringe order",
                prm.get("Fringe order"),
                "the fringe order must be > 0.");
        require(histogram_maximum > 0,
                path + "Histogram maximum",
                prm.get("Histogram maximum"),
                "the histogram range must be > 0 Pa.");
        require(accumulation_start >= 0,
                path + "Accumulation start",
                prm.get("Accumulation start"),
                "the start of the window must be >= 0 s.");
        require(accumulation_end >= accumulation_start,
                path + "Accumulation end",
                prm.get("Accumulation end"),
                "the end of the window must be >= 'Accumulation start'.");
        require(threshold >= 0,
                path + "Stress threshold",
                prm.get("Stress threshold"),
                "the threshold must be >= 0 Pa.");
      }
      prm.leave_subsection();
    }
  } // namespace parameters
} // namespace gmpm
