// Wear lowers the structural resistance: three passovers of the rigid 0 deg
// sinusoid, each removing up to delta_max l_e = 0.1 x 20 um from the
// crests, where the contact carries the load. The effective friction mu_x
// (same averaging window in every passover: drag 0.25-0.5 lambda of a
// fresh sheet) must fall from passover to passover, towards the local mu =
// 0.15 of a flat tool (thesis 3.4.1, Figure 3.8), and stay above it.
#include "wear_test_tools.h"

#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

int
main()
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm,
                        "sinusoid",
                        0.02,
                        "run",
                        wear_test::short_drag(0.5) +
                          "subsection wear\n set max passovers = 3\n"
                          " set maximum depth ratio = 0.1\nend\n");
  wear::WearRunover<2> runover(prm);
  const auto           results = runover.run();
  std::ofstream        out("output");
  out << results.size() << " passovers\n";
  for (unsigned int p = 1; p < results.size(); ++p)
    out << "mu_x of passover " << p + 1 << " below passover " << p << ": "
        << (results[p].mu_x < results[p - 1].mu_x ? "yes" : "no") << '\n';
  out << "mu_x of the last passover above the local mu = 0.15: "
      << (results.back().mu_x > 0.15 ? "yes" : "no") << '\n';
  for (const auto &r : results)
    std::cout << std::setprecision(6) << "passover " << r.passover
              << ": cycles " << r.cycles_before << " mu_x " << r.mu_x
              << " max wear depth " << r.max_wear_depth << std::endl;
}
