// Effective friction identity (3.16) on the rigid 0 deg sinusoid: the
// effective friction coefficient from the reaction of the dragged top
// equals the ratio of the integrated contact tractions, sum t_T dA / sum
// t_N dA, to 1e-6, although the local tractions are anything but uniform
// (the contact sits on the crests). And the structure resists sliding: mu_x
// exceeds the local mu = 0.15. A coarse mesh (l_e = 20 um) and a drag over
// half a period keep the test short.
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
  wear_test::parameters(
    prm, "sinusoid", 0.02, "run", wear_test::short_drag(0.5));
  wear::WearRunover<2> runover(prm);
  const auto           r = runover.run().front();
  std::ofstream        out("output");
  out << "mu_x from the top's reaction equals the contact tractions' ratio "
         "to 1e-6: "
      << (std::abs(r.mu_x_reaction - r.mu_x) <= 1e-6 * r.mu_x ? "yes" : "no")
      << "\nmu_x above the local mu = 0.15: " << (r.mu_x > 0.15 ? "yes" : "no")
      << '\n';
  std::cout << std::setprecision(10) << "mu_x " << r.mu_x << " reaction "
            << r.mu_x_reaction << std::endl;
}
