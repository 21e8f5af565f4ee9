// The deformable tool (b), flat, in 2d and 3d: the sheet cut-out (l_e = 13 um
// in 2d, 40 um in 3d over a width of 2 l_e; contact points that match
// neither the tool's grid nor its vertices, 0.5 l_e) pressed with t_ext = 250
// MPa on the elastic tool (E = 210 GPa, nu = 0.3) and slid over a tenth of a
// period:
//  - contact patch test with non-matching surface meshes: every contact
//    point carries t_ext within 1 % (the periodic sheet loads the whole tool
//    uniformly, so the tool sinks uniformly and stays flat);
//  - Coulomb mu = 0.15: the effective friction (3.18) equals mu within 0.5 %;
//  - the surface did deflect: at every grid node the uniform sinking of the
//    uniaxial-strain layer (periodic in x, and z in 3d), p H (1 + nu)(1 - 2 nu)
//    / (E (1 - nu)), within 1 % (the rigid tool's contact would pass the first
//    two checks without it).
#include "wear_test_tools.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

using namespace surfin;

template <int dim>
void
check(const double element_size, std::ostream &out)
{
  dealii::ParameterHandler prm;
  std::string              extra =
    wear_test::short_drag(0.1) + "subsection tool\n set model = elastic\n";
  if (dim == 3)
    extra +=
      " set invariant width = " + std::to_string(2 * element_size) + "\n";
  extra += "end\n";
  wear_test::parameters<dim>(prm, "flat", element_size, "run", extra);
  wear::WearRunover<dim> runover(prm);
  const auto             results = runover.run();
  const double           t_ext = 250.0, mu = 0.15;

  const std::vector<double> pressures = runover.contact_pressures();
  double                    deviation = 0.0;
  for (const double p : pressures)
    deviation = std::max(deviation, std::abs(p - t_ext) / t_ext);

  // The deflection of the last increment at every grid node of the tool.
  const double E = 210000.0, nu = 0.3, H = 0.2;
  const double sinking =
    t_ext * H * (1.0 + nu) * (1.0 - 2.0 * nu) / (E * (1.0 - nu));
  const std::vector<double> &deflection    = runover.tool_deflection();
  double                     sinking_error = deflection.empty() ? 1.0 : 0.0;
  for (const double delta : deflection)
    sinking_error =
      std::max(sinking_error, std::abs(-delta - sinking) / sinking);

  out << dim << "d: " << pressures.size()
      << " contact points; every one within 1 % of t_ext = 250 MPa: "
      << (deviation <= 0.01 ? "yes" : "no") << '\n'
      << "mu_x within 0.5 % of 0.15: "
      << (std::abs(results.front().mu_x - mu) <= 0.005 * mu ? "yes" : "no")
      << '\n'
      << "tool surface sunk by the uniaxial-strain deflection within 1 % at "
      << "all " << deflection.size()
      << " grid nodes: " << (sinking_error <= 0.01 ? "yes" : "no") << '\n';
  std::cout << dim << "d: largest pressure deviation " << deviation << ", mu_x "
            << results.front().mu_x << ", sinking error " << sinking_error
            << std::endl;
}


int
main()
{
  std::ofstream out("output");
  check<2>(0.013, out);
  check<3>(0.04, out);
}
