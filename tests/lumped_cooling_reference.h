// The lumped-capacity solution of a body cooling by convection and
// radiation (5.45): with a uniform temperature T(t),
//   t(T) = rho c A / P int_T^{T_i} dT' / [h (T' - T_inf)
//          + eps sigma (T'^4 - T_inf^4)]      (temperatures in kelvin),
// A / P the area over the cooled perimeter of the 2d section (Incropera et
// al., Fundamentals of Heat and Mass Transfer, 6th ed., 5.3, with
// radiation). Used by the tests that check a cooling body against it.
#pragma once

#include <surfin/thermal/surface_heat_loss.h>

namespace test_tools
{
  /// t(T) by composite Simpson in T' from @p theta to @p theta_initial.
  inline double
  lumped_cooling_time(const double theta,
                      const double theta_initial,
                      const double rho_c,
                      const double area_over_perimeter,
                      const surfin::thermal::SurfaceHeatLoss &loss)
  {
    const unsigned int m   = 2000;
    double             sum = 0.0;
    for (unsigned int k = 0; k <= m; ++k)
      {
        const double T = theta + (theta_initial - theta) * k / m;
        sum += (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0)) / -loss.flux(T);
      }
    return rho_c * area_over_perimeter * sum * (theta_initial - theta) /
           (3.0 * m);
  }
} // namespace test_tools
