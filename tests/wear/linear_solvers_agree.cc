// 'solver/linear solver': KLU with the pivots reused through the passover and
// UMFPACK with fresh pivots are both exact LU factorisations, so a passover
// over the flat rigid tool (no ploughing: a unique sliding state, mu_bar = mu)
// gives the same effective friction and worn volume with either, up to
// round-off. (Their Newton iterations need not be equal: the last ones meet
// the force tolerance of 1e-10 F_ext near the round-off floor, 18 against
// 20 here.)
#include "wear_test_tools.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

wear::PassoverResult
run(const std::string &solver)
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm,
                        "flat",
                        0.02,
                        "output_" + solver,
                        "subsection solver\n set linear solver = " + solver +
                          "\nend\n");
  wear::WearRunover<2> runover(prm);
  return runover.run().front();
}

int
main()
{
  std::ofstream out("output");
  const auto    klu     = run("KLU");
  const auto    umfpack = run("UMFPACK");
  auto close = [](const double a, const double b, const double tolerance) {
    return std::abs(a - b) <= tolerance * std::abs(b) ? "yes" : "no";
  };
  out << "mu_x within 0.5 % of 0.15 (KLU, UMFPACK): "
      << close(klu.mu_x, 0.15, 0.005) << ", "
      << close(umfpack.mu_x, 0.15, 0.005)
      << "\nmu_x the same to 1e-8: " << close(klu.mu_x, umfpack.mu_x, 1e-8)
      << "\nworn volume the same to 1e-8: "
      << close(klu.volume_per_cycle, umfpack.volume_per_cycle, 1e-8) << '\n';
  std::cout << std::setprecision(15) << "KLU: mu_x " << klu.mu_x << " volume "
            << klu.volume_per_cycle << " Newton " << klu.newton_iterations
            << "\nUMFPACK: mu_x " << umfpack.mu_x << " volume "
            << umfpack.volume_per_cycle << " Newton "
            << umfpack.newton_iterations << std::endl;
}
