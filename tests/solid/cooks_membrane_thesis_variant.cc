// The elastoplastic Cook's membrane of the thesis (section 4.5.1, E = 70,
// nu = 0.3, linear hardening, 3 N in 100 steps on a 16 x 16 grid) runs to
// the end as PFEM with each element, and P1P1 with alpha_s^phi = 2 and = K/10.
// The thesis (figure 4.24) reports TRI3 as the stiffest, TRI6 slightly
// softer than P1P1, and no visible influence of alpha_s^phi; the order of the
// tip displacements is checked, the values are printed to 3 digits. P1P1 PFEM,
// whose remeshes change the connectivity and so transfer (F~, F_p, eps_p) by
// interpolation, must stay within 1 % of P1P1 FEM (no transfer).
#include "solid_test_tools.h"

#include <map>

int
main()
{
  try
    {
      std::map<std::string, double> tip;
      for (const std::string variant : {"TRI3", "TRI6", "P1P1", "P1P1 K/10"})
        {
          const std::string        element  = variant.substr(0, 4);
          std::vector<std::string> settings = {
            "output/directory=" + element + (variant.size() > 4 ? "-K10" : ""),
            "output/vtu every=0",
            "discretisation/element=" + element,
            "discretisation/stabilisation factor=" +
              std::string(variant == "P1P1" ? "2" : "K/10")};
          const auto summary =
            test_tools::run_scene("cooks_membrane_thesis", settings);
          tip[variant] = summary.final_monitor_uy;
          std::cout << variant << " PFEM: "
                    << (summary.completed ? "ran to the end" : "stopped")
                    << ", steps " << summary.n_steps << ", tip u_y = "
                    << std::round(summary.final_monitor_uy * 100) / 100
                    << std::endl;
        }
      const auto fem = test_tools::run_scene("cooks_membrane_thesis",
                                             {"output/directory=P1P1-FEM",
                                              "output/vtu every=0",
                                              "discretisation/method=FEM"});
      const auto changed =
        test_tools::history_column("P1P1", "n_changed_elements");
      unsigned int n_remeshes_with_changes = 0;
      for (const double n : changed)
        n_remeshes_with_changes += n > 0;
      std::cout << "P1P1 PFEM steps whose remesh changed cells: "
                << (n_remeshes_with_changes > 10 ? "more than 10" : "few")
                << "; PFEM within 1 % of FEM: "
                << (std::abs(tip["P1P1"] / fem.final_monitor_uy - 1) < 0.01
                      ? "yes"
                      : "no")
                << std::endl;
      std::cout << "TRI3 stiffest: "
                << (tip["TRI3"] < tip["P1P1"] && tip["TRI3"] < tip["TRI6"]
                      ? "yes"
                      : "no")
                << std::endl
                << "TRI6 softer than P1P1: "
                << (tip["TRI6"] > tip["P1P1"] ? "yes" : "no") << std::endl
                << "alpha_s^phi = 2 and K/10 within 1 %: "
                << (std::abs(tip["P1P1"] / tip["P1P1 K/10"] - 1) < 0.01 ? "yes"
                                                                        : "no")
                << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
