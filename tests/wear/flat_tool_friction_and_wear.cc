// One passover of the 2d sheet cut-out on a flat rigid tool with Coulomb
// friction mu = 0.15 (thesis 3.4.1 sheet and load):
//  - the effective friction (3.18) from the contact forces equals mu within
//    0.5 % (a flat tool has no structural resistance: mu_bar = mu exactly),
//  - the same from the reaction of the dragged top (3.16) agrees with the
//    integrated contact tractions to 1e-6,
//  - the worn volume equals K sum(F_T . s) (dissipation law) and K~ sum(F_N
//    |s|) (pressure law) over the drag increments to 1e-6 relative, and the
//    tool's grid holds exactly what the contact points deposited,
//  - the upscaling never exceeds delta_max l_e, and paired periodic unknowns
//    agree.
#include "wear_test_tools.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

wear::PassoverResult
run(const std::string &law, double &max_depth_ratio_used, double &mismatch)
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm,
                        "flat",
                        0.02,
                        "output_" + law,
                        "subsection wear\n set law = " + law + "\nend\n");
  wear::WearRunover<2> runover(prm);
  const auto           results = runover.run();
  const auto          &r       = results.front();
  max_depth_ratio_used = r.upscaling * r.max_depth_per_cycle / (0.02 * 0.02);
  mismatch             = runover.periodicity_mismatch();
  return r;
}

int
main()
{
  std::ofstream out("output");
  const double  K = 1e-9, mu = 0.15;
  for (const std::string law : {"dissipation", "pressure"})
    {
      double     ratio = 0, mismatch = 0;
      const auto r = run(law, ratio, mismatch);
      out << law << " law: ";
      out << "mu_x within 0.5 % of 0.15: "
          << (std::abs(r.mu_x - mu) <= 0.005 * mu ? "yes" : "no")
          << "; reaction and contact tractions agree to 1e-6: "
          << (std::abs(r.mu_x_reaction - r.mu_x) <= 1e-6 * r.mu_x ? "yes"
                                                                  : "no");
      const double expected =
        law == "dissipation" ? K * r.drag_work : mu * K * r.normal_sliding;
      out << "; worn volume = "
          << (law == "dissipation" ? "K sum(F_T . s)" : "K~ sum(F_N |s|)")
          << " to 1e-6: "
          << (std::abs(r.volume_per_cycle - expected) <= 1e-6 * expected ? "yes"
                                                                         : "no")
          << "; grid holds the deposited volume: "
          << (std::abs(r.grid_volume_per_cycle - r.volume_per_cycle) <=
                  1e-12 * r.volume_per_cycle
                ? "yes"
                : "no")
          << "; M max V_W <= delta_max l_e: "
          << (ratio <= 1.0 + 1e-12 ? "yes" : "no")
          << "; periodic unknowns match: " << (mismatch <= 1e-14 ? "yes" : "no")
          << '\n';
      std::cout << std::setprecision(12) << law << ": mu_x " << r.mu_x
                << " reaction " << r.mu_x_reaction << " volume "
                << r.volume_per_cycle << " expected " << expected << " grid "
                << r.grid_volume_per_cycle << " ratio " << ratio << " mismatch "
                << mismatch << std::endl;
    }
}
