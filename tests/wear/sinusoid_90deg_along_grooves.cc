// Sliding along the grooves (90 deg, 3d cut-out lambda = lambda_lat =
// 200 um): the structure does not resist the sliding, and the thesis finds
// the local mu = 0.15 (3.4.1). Exactly: every contact point slips in x, which
// lies in the surface's tangent plane, so t_T = mu p e_x, F_x = mu sum p dA
// and F_N = sum p n_y dA, hence mu <= mu_x <= mu / cos(theta_max) with the
// largest slope tan(theta_max) = 2 pi A / lambda_0 = 0.314 of the sinusoid;
// the lateral coefficient mu_z vanishes by symmetry. Coarse (l_e = 40 um),
// drag over a fifth of a period.
#include "wear_test_tools.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

int
main()
{
  dealii::ParameterHandler prm;
  wear_test::parameters<3>(prm,
                           "sinusoid",
                           0.04,
                           "run",
                           wear_test::short_drag(0.2) +
                             "subsection tool\n set sliding angle = 90\nend\n");
  wear::WearRunover<3> runover(prm);
  const auto           r         = runover.run().front();
  const double         mu        = 0.15;
  const double         max_slope = 2.0 * M_PI * 0.01 / 0.2;
  std::ofstream        out("output");
  out << "mu <= mu_x <= mu / cos(theta_max): "
      << (r.mu_x >= mu * (1.0 - 1e-9) &&
              r.mu_x <= mu * std::sqrt(1.0 + max_slope * max_slope)
            ? "yes"
            : "no")
      << "\nmu_z below 1e-6 mu_x: "
      << (std::abs(r.mu_z) <= 1e-6 * r.mu_x ? "yes" : "no") << '\n';
  std::cout << std::setprecision(8) << "mu_x " << r.mu_x << " mu_z " << r.mu_z
            << std::endl;
}
