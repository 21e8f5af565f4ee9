// Frictional Hertz contact with partial slip, cattaneo_mindlin.prm (the
// ANSYS VM272 setup as one cylinder R* = 4 mm on a block of the same
// material, E = 200 MPa, nu = 0.3, mu = 0.2): pressed with P = 10.1 N/mm,
// then pulled with Q = 0.93 N/mm. References (Cattaneo 1938, Mindlin 1949;
// Johnson, Contact Mechanics, 1985, 4.2 and 7.1), with P and Q the
// reactions reached:
// - under the normal load alone there is no shear (one material): the nodal
//   shear traction over mu p within 0.8 a has an rms below 0.15;
// - under P and Q the stick zone has the half width c = a sqrt(1 - Q/(mu P)),
//   a = sqrt(4 P R* / (pi E*)), E* = E / (2 (1 - nu^2)); c is fitted to the
//   nodal ratio q / p = mu [1 - sqrt((c^2 - x^2) / (a^2 - x^2))] (stick,
//   |x| < c) and mu (slip) over |x| < 0.9 a, and must be within 5 % of the
//   formula, the fit's rms below 0.1 mu;
// - no active contact element ends a step in tension (the converged state
//   agrees with the frozen contact statuses).
// With the thesis' alpha_stab = 0.01 instead of the scene's 1 the method
// fails here, which the test shows too: the stick traction alternates from
// node to node, the converged states contradict the frozen stick and slip
// statuses, and the time step collapses in the normal stage.
#include "solid_test_tools.h"

#include <cmath>

namespace
{
  constexpr double mu = 0.2, R = 4.0, E = 200.0, nu = 0.3;

  struct Profile
  {
    std::vector<double> x, ratio;
  };

  // The ratio |shear| / pressure of the block's loaded boundary points,
  // about the pressure-weighted centre of the contact.
  Profile
  profile(const std::string &file)
  {
    Profile result;
    double  weighted = 0, total = 0;
    for (const auto &node : test_tools::read_contact_nodes(file))
      if (node.body == 0 && node.pressure > 0)
        {
          result.x.push_back(node.x);
          result.ratio.push_back(std::abs(node.shear) / node.pressure);
          weighted += node.x * node.pressure;
          total += node.pressure;
        }
    for (double &x : result.x)
      x -= weighted / total;
    return result;
  }

  // Active contact elements with a negative pressure in the four outputs.
  unsigned int
  n_active_in_tension(const std::string &folder)
  {
    unsigned int n = 0;
    for (unsigned int k = 1; k <= 4; ++k)
      {
        const std::string file =
          folder + "/contact-elements-0000" + std::to_string(k) + ".csv";
        const auto pressure = test_tools::csv_column(file, "pressure");
        const auto status   = test_tools::csv_column(file, "status");
        for (unsigned int i = 0; i < pressure.size(); ++i)
          if (status[i] != 0 && pressure[i] < 0)
            ++n;
      }
    return n;
  }


  void
  check(const double alpha_stab)
  {
    surfin::solid::RunSummary summary;
    try
      {
        summary = test_tools::run_scene("cattaneo_mindlin",
                                        {"contact/alpha stab=" +
                                           std::to_string(alpha_stab),
                                         "output/directory=results",
                                         "output/vtu every=0"});
      }
    catch (const std::exception &)
      {
        // The time step collapsed: the statuses never settle.
        std::cout << std::fixed << std::setprecision(2) << "alpha_stab "
                  << alpha_stab << ": completed no" << std::endl;
        return;
      }
    const double P = -summary.final_reaction_force;
    const double Q = summary.final_reaction_force_x;
    const double a = std::sqrt(4 * P * R / (M_PI * E / (2 * (1 - nu * nu))));
    const double expected = std::sqrt(1 - Q / (mu * P));

    // Normal stage (the output at t = 0.5).
    const Profile normal = profile("results/contact-nodes-00002.csv");
    double        sum    = 0;
    unsigned int  n      = 0;
    for (std::size_t k = 0; k < normal.x.size(); ++k)
      if (std::abs(normal.x[k]) < 0.8 * a)
        {
          sum += std::pow(normal.ratio[k] / mu, 2);
          ++n;
        }
    const double normal_rms = std::sqrt(sum / n);

    // Tangential stage (the end).
    const Profile loaded = profile("results/contact-nodes-00004.csv");
    double        best = 0, best_error = 1e30;
    for (unsigned int i = 0; i <= 2000; ++i)
      {
        const double c     = a * (0.3 + 0.69 * i / 2000.0);
        double       error = 0;
        n                  = 0;
        for (std::size_t k = 0; k < loaded.x.size(); ++k)
          {
            const double x = loaded.x[k];
            if (std::abs(x) >= 0.9 * a)
              continue;
            const double model =
              std::abs(x) < c
                ? mu * (1 - std::sqrt((c * c - x * x) / (a * a - x * x)))
                : mu;
            error += std::pow(loaded.ratio[k] - model, 2);
            ++n;
          }
        if (error < best_error)
          {
            best_error = error;
            best       = c;
          }
      }
    const double fit_rms = std::sqrt(best_error / n) / mu;
    const double off     = best / a / expected - 1;
    std::cout << std::fixed << std::setprecision(2) << "alpha_stab "
              << alpha_stab << ": completed "
              << (summary.completed ? "yes" : "no")
              << "; normal load: shear rms below 0.15 mu p: "
              << (normal_rms < 0.15 ? "yes" : "no") << "; c/a from the formula "
              << expected << ", fitted within 5 %: "
              << (std::abs(off) <= 0.05 ? "yes" : "no")
              << ", fit rms below 0.1 mu: " << (fit_rms < 0.1 ? "yes" : "no")
              << "; active elements in tension: "
              << n_active_in_tension("results") << std::endl;
  }
} // namespace

int
main()
{
  check(1.0);
  check(0.01);
}
