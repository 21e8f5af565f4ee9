// Hertz line contact, the NAFEMS cylinder roller (code_aster SSNP154): a
// steel cylinder R = 50 mm (E = 210000, nu = 0.3) on an aluminium block
// (E = 70000, nu = 0.3), plane strain, half model. Hertz (K. L. Johnson,
// Contact Mechanics, 1985, section 4.3) at the load P per unit thickness
// reached: half width a = sqrt(4 P R / (pi E*)), peak pressure
// p0 = 2 P / (pi a), profile p0 sqrt(1 - x^2 / a^2) (a = 6.21 mm and
// p0 = 3585 MPa at SSNP154's 35 kN). The pressure is that of the nodal
// contact forces on each body's surface; a and p0 come from a least-squares
// fit of p^2 = p0^2 - (p0/a)^2 x^2 over |x| < 0.9 a. Asked: a and p0 within
// 3 %, the profile within 5 % (relative L2 over |x| < 0.9 a), in FEM and in
// PFEM mode (TRI3, P1P1; TRI6 in PFEM, with the contact on its corners), and
// with the whole roller instead of the half model; and the contact forces on
// the two bodies balance.
#include "solid_test_tools.h"

#include <tuple>

namespace
{
  const char *
  yes_no(const bool condition)
  {
    return condition ? "yes" : "no";
  }
} // namespace

int
main()
{
  const double R = 50.0, E_star = 1.0 / (0.91 / 210000.0 + 0.91 / 70000.0);
  for (const auto &[element, method, full] :
       std::vector<std::tuple<std::string, std::string, bool>>{
         {"TRI3", "FEM", false},
         {"TRI3", "PFEM", false},
         {"P1P1", "FEM", false},
         {"TRI6", "PFEM", false},
         {"TRI3", "FEM", true}})
    {
      // The full model (no symmetry line) with the load of the half one.
      const auto summary =
        test_tools::run_scene("hertz_cylinder",
                              {"discretisation/element=" + element,
                               "discretisation/method=" + method,
                               std::string("cylinder on block/full model=") +
                                 (full ? "true" : "false"),
                               "output/directory=results",
                               "output/vtu every=0"});
      const double P  = -(full ? 1.0 : 2.0) * summary.final_reaction_force;
      const double a  = std::sqrt(4.0 * P * R / (M_PI * E_star));
      const double p0 = 2.0 * P / (M_PI * a);
      std::cout << element << " " << method << (full ? " full model" : "")
                << ": completed " << yes_no(summary.completed)
                << ", load within 2 % of 35 kN: "
                << yes_no(std::abs(P - 35000.0) < 700.0) << std::endl;

      const auto nodes =
        test_tools::read_contact_nodes("results/contact-nodes-00004.csv");
      double force[2] = {0.0, 0.0};
      for (const auto &node : nodes)
        force[node.body] += node.force_y;
      std::cout << "  contact forces on block and cylinder balance to 1e-6: "
                << yes_no(std::abs(force[0] + force[1]) <= 1e-6 * P)
                << ", and equal the load to 1e-6: "
                << yes_no(std::abs(-(full ? 1.0 : 2.0) * force[0] - P) <=
                          1e-6 * P)
                << std::endl;
      for (const int body : {0, 1})
        {
          // Least squares of p^2 = A - B x^2 (the node on the symmetry line
          // has half a share and no single normal: left out, also from the
          // full model).
          double                                 s[3][3] = {}, rhs[2] = {};
          std::vector<std::pair<double, double>> profile;
          for (const auto &node : nodes)
            if (node.body == body && std::abs(node.x) > 1e-9 &&
                std::abs(node.x) < 0.9 * a)
              {
                const double x2 = node.x * node.x,
                             p2 = node.pressure * node.pressure;
                s[0][0] += 1.0, s[0][1] -= x2, s[1][1] += x2 * x2;
                rhs[0] += p2, rhs[1] -= x2 * p2;
                profile.emplace_back(node.x, node.pressure);
              }
          s[1][0]           = s[0][1];
          const double det  = s[0][0] * s[1][1] - s[0][1] * s[1][0];
          const double A    = (rhs[0] * s[1][1] - s[0][1] * rhs[1]) / det;
          const double B    = (s[0][0] * rhs[1] - s[1][0] * rhs[0]) / det;
          const double p0_f = std::sqrt(A), a_f = std::sqrt(A / B);
          double       error = 0.0, norm = 0.0;
          for (const auto &[x, p] : profile)
            {
              const double hertz = p0 * std::sqrt(1.0 - x * x / (a * a));
              error += (p - hertz) * (p - hertz);
              norm += hertz * hertz;
            }
          const double l2 = std::sqrt(error / norm);
          std::cout << "  " << (body == 0 ? "block" : "cylinder") << ": "
                    << profile.size() << " nodes under |x| < 0.9 a; a within "
                    << "3 %: " << yes_no(std::abs(a_f / a - 1.0) < 0.03)
                    << ", p0 within 3 %: "
                    << yes_no(std::abs(p0_f / p0 - 1.0) < 0.03)
                    << ", profile within 5 %: " << yes_no(l2 < 0.05)
                    << std::endl;
        }
    }
}
