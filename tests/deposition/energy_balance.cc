// The energy balance of the deposition solver: the internal energy of the
// elements (PhaseMixture::internal_energy(): rho_0 [(zeta c_mel + (1 - zeta)
// c_sol) theta_abs + zeta L], latent heat included) changes by exactly the
// heat that crossed the boundary, to 1e-6 of the heat put in, at every step.
// The one-element scene with the transformation heat, held at rest (no
// gravity, no thermal expansion, transformation stretch 1: no mechanical
// heat), heated by 50 W/mm^3 for 100 ms from 1150 C through the melt range
// (peak near 2000 C): first without boundary losses (internal energy change
// = external heat), then losing heat through its hypotenuse by convection
// and radiation (= external heat - surface loss); the latent heat's share
// of the change is printed.
#include <deal.II/base/multithread_info.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "deposition_test_tools.h"

using namespace surfin;

namespace
{
  const std::string heated_element = R"(
subsection scene
  set type = one element
end
subsection material
  set transformation heat    = true
  set transformation stretch = 1
  subsection solid
    set thermal expansion = 0
  end
end
subsection loads
  set gravity = 0, 0
end
subsection time
  set end time          = 300
  set output interval   = 20
  set initial time step = 1
  set maximum time step = 5
end
subsection remeshing
  set remesh = false
end
subsection output
  set vtu every    = 0
  set print timing = false
end
)";

  /// Runs the heated element into @p directory with @p extra settings;
  /// returns the columns of its history.csv.
  std::map<std::string, std::vector<double>>
  run(const std::string &directory, const std::string &extra)
  {
    std::ostringstream log;
    deposition_test::run(heated_element + "subsection output\n" +
                           " set directory = " + directory + "\nend\n" + extra,
                         log);
    return deposition_test::read_history(directory);
  }

  void
  check(const char        *name,
        const std::string &directory,
        const std::string &extra)
  {
    auto          c = run(directory, extra);
    std::ifstream summary(directory + "/summary.json");
    // The internal energy at the start is in summary.json.
    std::string  text((std::istreambuf_iterator<char>(summary)),
                     std::istreambuf_iterator<char>());
    const auto   key   = text.find("\"initial_internal_energy\": ");
    const double U_0   = std::stod(text.substr(key + 27));
    double       worst = 0.0;
    for (std::size_t i = 0; i < c["time"].size(); ++i)
      {
        const double change = c["internal_energy"][i] - U_0;
        const double crossed =
          c["external_heat"][i] - c["surface_heat_loss"][i] - c["sink_heat"][i];
        worst =
          std::max(worst, std::abs(change - crossed) / c["external_heat"][i]);
      }
    const std::size_t last = c["time"].size() - 1;
    const double      area = 0.5, L = 260e3, rho = 7.8e-3; // Table 5.1
    std::cout << name << ": t = " << c["time"][last] << " ms, peak "
              << std::setprecision(5)
              << *std::max_element(c["max_temperature"].begin(),
                                   c["max_temperature"].end())
              << " C, max melt fraction " << std::setprecision(3)
              << *std::max_element(c["max_melt_fraction"].begin(),
                                   c["max_melt_fraction"].end())
              << std::endl
              << "  external heat " << std::setprecision(6)
              << c["external_heat"][last] << " mJ/mm, surface loss "
              << c["surface_heat_loss"][last]
              << " mJ/mm, internal energy change "
              << c["internal_energy"][last] - U_0 << " mJ/mm" << std::endl
              << "  latent heat of melting the whole element rho L A = "
              << rho * L * area << " mJ/mm" << std::endl
              << "  change = heat crossed to 1e-6 of the heat put in at every "
                 "step: "
              << (worst < 1e-6 ? "yes" : "NO") << std::endl;
  }
} // namespace

int
main()
{
  dealii::MultithreadInfo::set_thread_limit(1);
  check("without boundary losses",
        "insulated",
        "subsection heat loss\n subsection plate\n set emissivity = 0\n"
        " set heat transfer coefficient = 0\n end\nend\n");
  check("with convection and radiation", "losing", "");
}
