// Contact patch test: the flat sheet cut-out pressed on the flat rigid tool
// with t_ext = 250 MPa and slid over a short distance. The contact points
// (Gauss points of the sheet's bottom faces, graded 0.8 l_e there) do not
// match the tool's wear grid (0.5 l_e) nor the cut-out's period (l_e = 13 um
// does not divide lambda = 200 um), and the top is tied to one master
// unknown. A flat tool must see the uniform pressure t_ext at every contact
// point, within 1 %.
#include "wear_test_tools.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

using namespace surfin;

int
main()
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm, "flat", 0.013, "run", wear_test::short_drag(0.1));
  wear::WearRunover<2> runover(prm);
  runover.run();
  const std::vector<double> pressures = runover.contact_pressures();
  const double              t_ext     = 250.0;
  double                    deviation = 0.0;
  for (const double p : pressures)
    deviation = std::max(deviation, std::abs(p - t_ext) / t_ext);
  std::ofstream out("output");
  out << pressures.size()
      << " contact points; every one within 1 % of t_ext = 250 MPa: "
      << (deviation <= 0.01 ? "yes" : "no") << '\n';
  std::cout << "largest relative deviation " << deviation << std::endl;
}
