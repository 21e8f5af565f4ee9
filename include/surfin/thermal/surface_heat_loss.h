#pragma once

#include <deal.II/base/parameter_handler.h>

namespace surfin
{
  namespace thermal
  {
    /**
     * Heat exchange of a free surface with its surroundings, (5.45):
     * convection and radiation,
     *   Q_sur = -h_c (theta - theta_inf)
     *           - eps sigma (theta_abs^4 - theta_inf,abs^4),
     * positive into the body, with theta_abs = theta - absolute zero.
     * Knows nothing of meshes; the surface element asks it for the flux
     * and its derivative.
     */
    struct SurfaceHeatLoss
    {
      double heat_transfer_coefficient = 80e-6;
      double emissivity                = 0.4;
      double ambient_temperature       = 25.0;
      double stefan_boltzmann_constant = 5.6704e-14;
      double absolute_zero             = -273.15;

      /// Q_sur at the surface temperature @p theta.
      double
      flux(const double theta) const;

      /// d Q_sur / d theta.
      double
      flux_derivative(const double theta) const;

      /// Declares "heat transfer coefficient", "emissivity", "ambient
      /// temperature" and "Stefan-Boltzmann constant" in the current
      /// subsection, with the values of @p defaults as defaults (those of
      /// the member initializers: the baseplate of Table 5.2, units g-mm-ms).
      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const SurfaceHeatLoss    &defaults);
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads them; an InputError for a negative coefficient or an
      /// emissivity outside [0, 1]. @p absolute_zero is the run's.
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const double              absolute_zero);
    };
  } // namespace thermal
} // namespace surfin
