// The combined friction law (3.21) at the scarab load of thesis 3.4.2: a DP600
// sheet (Swift (3.23): K_s = 619 MPa, eps_0 = 0.00939, n = 0.296), t_ext =
// 1250 MPa, mu = 0.15, m = 0.34, on a flat rigid tool (2d, l_e = 20 um).
//  - k_f is the Swift law's initial yield stress over sqrt(3): K_s eps_0^n /
//    sqrt(3) = 89.75 MPa (to 1e-12). A regression check: k_f once came from
//    the linear law's initial yield stress, which a Swift sheet leaves at its
//    default of 1 MPa, so that the shear limit was 0.2 MPa instead of 30.5.
//  - With mu p = 187.5 MPa above m k_f = 30.5 MPa every contact point slips
//    at the shear limit, so a flat tool (no ploughing) transmits exactly
//    F_x = m k_f A: the effective friction factor m_bar = 0.34 and mu_bar =
//    m k_f / t_ext = 0.02441, both within 0.5 %.
//  - Worn over three passovers (each wears delta_max l_e at its deepest),
//    the tool keeps m_bar = 0.34 only if its wear stays lambda-periodic. With
//    the swept wear of the thesis the tool wears as a trapezoid along its
//    3 lambda; the periodic sheet meets a step at its periodic boundary,
//    contact opens and m_bar falls. With 'wear/tool wear = periodic' the
//    middle period's wear is repeated: every passover gives m_bar = 0.34
//    within 0.5 %, and the wear depth is the same in the three periods.
#include "wear_test_tools.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

using namespace surfin;

int
main()
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm, "flat", 0.02, "output_flat", R"(
subsection sheet
  subsection material
    subsection hardening
      set law                 = Swift
      set Swift coefficient   = 619
      set Swift strain offset = 0.00939
      set Swift exponent      = 0.296
    end
  end
end
subsection contact
  set law             = combined
  set coefficient     = 0.15
  set friction factor = 0.34
end
subsection load
  set contact pressure = 1250
end
)");
  wear::WearRunoverParameters parameters;
  parameters.parse_parameters(prm, 2);
  const double k_f = 619.0 * std::pow(0.00939, 0.296) / std::sqrt(3.0);

  std::ofstream out("output");
  out << "k_f = K_s eps_0^n / sqrt(3) = " << std::setprecision(4) << k_f
      << " MPa to 1e-12: "
      << (std::abs(parameters.friction.shear_yield_strength - k_f) <=
              1e-12 * k_f
            ? "yes"
            : "no")
      << '\n';

  wear::WearRunover<2> runover(prm);
  const auto           r        = runover.run().front();
  const double         expected = 0.34 * k_f / 1250.0;
  out << "m_bar within 0.5 % of 0.34: "
      << (std::abs(r.friction_factor - 0.34) <= 0.005 * 0.34 ? "yes" : "no")
      << "\nmu_bar within 0.5 % of m k_f / t_ext = " << expected << ": "
      << (std::abs(r.mu_x - expected) <= 0.005 * expected ? "yes" : "no")
      << '\n';
  std::cout << "m_bar " << r.friction_factor << " mu_x " << r.mu_x << " Newton "
            << r.newton_iterations << std::endl;

  for (const std::string tool_wear : {"swept", "periodic"})
    {
      prm.parse_input_from_string(
        "subsection output\n set directory = output_flat_" + tool_wear +
        "\nend\nsubsection wear\n set max passovers = 3\n set tool wear = " +
        tool_wear + "\nend\n");
      wear::WearRunover<2> worn(prm);
      const auto           passovers = worn.run();
      double               lowest_m  = passovers.front().friction_factor;
      for (const auto &p : passovers)
        {
          lowest_m = std::min(lowest_m, p.friction_factor);
          std::cout << tool_wear << " passover " << p.passover << " m_bar "
                    << p.friction_factor << " max wear depth "
                    << p.max_wear_depth << std::endl;
        }
      out << tool_wear << " wear, " << passovers.size()
          << " passovers: m_bar within 0.5 % of 0.34 in every passover: "
          << (std::abs(lowest_m - 0.34) <= 0.005 * 0.34 ? "yes" : "no");
      // The wear depth at x and x + lambda, x + 2 lambda (the grid's nodes
      // along x in 2d).
      const auto        &depth    = worn.tool().wear_depth();
      const unsigned int n_period = (depth.size() - 1) / 3;
      double             mismatch = 0.0;
      for (unsigned int i = 0; i < n_period; ++i)
        mismatch = std::max({mismatch,
                             std::abs(depth[i + n_period] - depth[i]),
                             std::abs(depth[i + 2 * n_period] - depth[i])});
      out << "; wear depth the same in the three periods (to 1e-12 of its "
          << "largest): "
          << (mismatch <= 1e-12 * passovers.back().max_wear_depth ? "yes"
                                                                  : "no")
          << '\n';
    }
}
