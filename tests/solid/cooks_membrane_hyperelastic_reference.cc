// Nearly incompressible hyperelastic Cook's membrane (Neo-Hooke, G =
// 80.1938, K = 400942, total load 100) against the converged tip
// displacement of about 6.9 (OpenGeoSys benchmark Mechanics/CooksMembrane,
// F-bar Q1: 6.859, 6.873, 6.891 with 20, 25, 30 elements per side; we take
// the interval [6.89, 6.93] for the converged value). TRI6 and P1P1 must come
// within 3 % of it; TRI3 locks and must be clearly stiffer (below 90 %).
#include "solid_test_tools.h"

int
main()
{
  try
    {
      const std::string scene = "cooks_membrane_hyperelastic";
      const double      low = 6.89, high = 6.93;
      test_tools::cooks_membrane_tip(scene, "TRI6", 16, low, high);
      test_tools::cooks_membrane_tip(scene, "P1P1", 16, low, high);
      const double u_tri3 =
        test_tools::cooks_membrane_tip(scene, "TRI3", 16, low, high);
      std::cout << "TRI3 clearly stiffer (below 90 % of the reference): "
                << (u_tri3 < 0.9 * low ? "yes" : "no") << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
