#include <surfin/base/input_error.h>
#include <surfin/thermal/surface_heat_loss.h>

#include <cmath>

namespace surfin
{
  namespace thermal
  {
    double
    SurfaceHeatLoss::flux(const double theta) const
    {
      const double T     = theta - absolute_zero;
      const double T_inf = ambient_temperature - absolute_zero;
      return -heat_transfer_coefficient * (theta - ambient_temperature) -
             emissivity * stefan_boltzmann_constant *
               (T * T * T * T - T_inf * T_inf * T_inf * T_inf);
    }


    double
    SurfaceHeatLoss::flux_derivative(const double theta) const
    {
      const double T = theta - absolute_zero;
      return -heat_transfer_coefficient -
             4.0 * emissivity * stefan_boltzmann_constant * T * T * T;
    }


    void
    SurfaceHeatLoss::declare_parameters(dealii::ParameterHandler &prm,
                                        const SurfaceHeatLoss    &defaults)
    {
      using dealii::Patterns::Tools::to_string;
      prm.declare_entry("heat transfer coefficient",
                        to_string(defaults.heat_transfer_coefficient),
                        dealii::Patterns::Double(),
                        "Convection coefficient h_c of (5.45) (W/(mm^2 K)).");
      prm.declare_entry("emissivity",
                        to_string(defaults.emissivity),
                        dealii::Patterns::Double(),
                        "Emissivity eps in [0, 1] of the radiation in "
                        "(5.45).");
      prm.declare_entry("ambient temperature",
                        to_string(defaults.ambient_temperature),
                        dealii::Patterns::Double(),
                        "theta_inf of (5.45) (C).");
      prm.declare_entry("Stefan-Boltzmann constant",
                        to_string(defaults.stefan_boltzmann_constant),
                        dealii::Patterns::Double(),
                        "sigma in the run's units (W/(mm^2 K^4)).");
    }


    void
    SurfaceHeatLoss::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_parameters(prm, SurfaceHeatLoss());
    }


    void
    SurfaceHeatLoss::parse_parameters(dealii::ParameterHandler &prm,
                                      const double              zero)
    {
      heat_transfer_coefficient = prm.get_double("heat transfer coefficient");
      emissivity                = prm.get_double("emissivity");
      ambient_temperature       = prm.get_double("ambient temperature");
      stefan_boltzmann_constant = prm.get_double("Stefan-Boltzmann constant");
      absolute_zero             = zero;
      require_parameter(heat_transfer_coefficient >= 0.0,
                        "heat transfer coefficient",
                        "must not be negative (is " +
                          prm.get("heat transfer coefficient") + ")");
      require_parameter(emissivity >= 0.0 && emissivity <= 1.0,
                        "emissivity",
                        "must lie in [0, 1] (is " + prm.get("emissivity") +
                          ")");
      require_parameter(stefan_boltzmann_constant >= 0.0,
                        "Stefan-Boltzmann constant",
                        "must not be negative");
      require_parameter(ambient_temperature > absolute_zero,
                        "ambient temperature",
                        "must lie above absolute zero");
    }
  } // namespace thermal
} // namespace surfin
