// The 45 deg cut-out (3d, lambda = lambda_lat = 283 um) with the top free
// or fixed in z. Free: nothing holds the sheet laterally, so equilibrium
// makes the net lateral contact force vanish, mu_z = 0. Fixed: the grooves
// push the sheet sideways and the top's lateral reaction gives mu_z > 0;
// the resulting tangential force lies between the sliding direction and the
// normal of the waves (thesis 3.4.1: 0 < alpha_res < 45 deg). Coarse (l_e =
// 40 um), drag over a fifth of a period.
#include "wear_test_tools.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

wear::PassoverResult
passover(const std::string &top_in_z)
{
  dealii::ParameterHandler prm;
  wear_test::parameters<3>(prm,
                           "sinusoid",
                           0.04,
                           "run_" + top_in_z,
                           wear_test::short_drag(0.2) +
                             "subsection tool\n set sliding angle = 45\nend\n"
                             "subsection load\n set top in z = " +
                             top_in_z + "\nend\n");
  wear::WearRunover<3> runover(prm);
  return runover.run().front();
}

int
main()
{
  const auto    free  = passover("free");
  const auto    fixed = passover("fixed");
  std::ofstream out("output");
  out << "top free in z: mu_z below 1e-6 mu_x: "
      << (std::abs(free.mu_z) <= 1e-6 * free.mu_x ? "yes" : "no")
      << "\ntop fixed in z: 0 < alpha_res < 45 deg: "
      << (fixed.alpha_res > 0.0 && fixed.alpha_res < 45.0 ? "yes" : "no")
      << '\n';
  std::cout << std::setprecision(6) << "free: mu_x " << free.mu_x << " mu_z "
            << free.mu_z << "; fixed: mu_x " << fixed.mu_x << " mu_z "
            << fixed.mu_z << " alpha_res " << fixed.alpha_res << std::endl;
}
