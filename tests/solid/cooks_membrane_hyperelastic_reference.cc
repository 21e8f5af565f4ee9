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
  return test_tools::check_cooks_membrane_reference(
    "cooks_membrane_hyperelastic", 16, 16, 6.89, 6.93);
}
