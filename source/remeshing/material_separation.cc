#include <surfin/base/input_error.h>
#include <surfin/remeshing/material_separation.h>

namespace surfin
{
  namespace remeshing
  {
    double
    MaterialSeparationParameters::alpha_factor(
      const double plastic_strain) const
    {
      if (!enable || plastic_strain <= onset_strain)
        return 1.0;
      if (plastic_strain >= failure_strain)
        return minimum_factor;
      return 1.0 - (1.0 - minimum_factor) * (plastic_strain - onset_strain) /
                     (failure_strain - onset_strain);
    }


    void
    MaterialSeparationParameters::declare_parameters(
      dealii::ParameterHandler &prm)
    {
      prm.declare_entry("enable",
                        "false",
                        dealii::Patterns::Bool(),
                        "Scale alpha down with the averaged equivalent "
                        "plastic strain of each triangle (section 4.3.3): "
                        "material separation where the material is "
                        "damaged.");
      prm.declare_entry("onset strain",
                        "1.5",
                        dealii::Patterns::Double(0),
                        "Equivalent plastic strain up to which alpha is "
                        "not reduced (figure 4.20).");
      prm.declare_entry("failure strain",
                        "3",
                        dealii::Patterns::Double(0),
                        "Equivalent plastic strain at which alpha reaches "
                        "its smallest value (linear in between).");
      prm.declare_entry("minimum factor",
                        "0.3",
                        dealii::Patterns::Double(0),
                        "alpha / alpha_max from the failure strain on, in "
                        "(0, 1]; below 0.58 every triangle whose strain "
                        "passed the failure strain is removed.");
    }


    void
    MaterialSeparationParameters::parse_parameters(
      dealii::ParameterHandler &prm)
    {
      enable         = prm.get_bool("enable");
      onset_strain   = prm.get_double("onset strain");
      failure_strain = prm.get_double("failure strain");
      minimum_factor = prm.get_double("minimum factor");
      require_parameter(failure_strain > onset_strain,
                        "failure strain",
                        "must be larger than the onset strain (is " +
                          prm.get("failure strain") + ")");
      require_parameter(minimum_factor > 0.0 && minimum_factor <= 1.0,
                        "minimum factor",
                        "must lie in (0, 1] (is " + prm.get("minimum factor") +
                          ")");
    }
  } // namespace remeshing
} // namespace surfin
