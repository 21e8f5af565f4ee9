// The deposition solver on the one-element scene, checked against the
// lumped-capacity solution t(T) of ../lumped_cooling_reference.h: a solid
// TRI3 element of baseplate material (Table 5.1, conductivity x 1000 so
// that its temperature is uniform, thermal expansion off so that its
// shape stays) cools from 1000 C through its hypotenuse by the baseplate's
// convection and radiation (Table 5.2); A / P = 0.5 / sqrt(2) mm. The
// simulated time must reach each temperature within 0.5 % of t(T). Then a
// run stopped after 40 steps and resumed from its restart file must write
// the same history as the uninterrupted one, and inconsistent time steps
// are refused before any work.
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parameter_handler.h>

#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_pfem.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../file_tools.h"
#include "../lumped_cooling_reference.h"
#include "deposition_test_tools.h"

using namespace surfin;

namespace
{
  const std::string cooling_scene = R"(
subsection scene
  set type = one element
  subsection one element
    set initial temperature = 1000
    set heat source         = 0
  end
end
subsection material
  set transformation heat = false
  subsection solid
    set heat conductivity = 23.4
    set thermal expansion = 0
  end
  subsection melt
    set heat conductivity = 30.5
  end
end
subsection loads
  set gravity = 0, 0
end
subsection time
  set end time          = 4000
  set output interval   = 500
  set initial time step = 5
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

  /// Run the cooling scene with @p extra settings; the progress lines go to
  /// @p log.
  deposition::DepositionSummary
  run(const std::string &extra, std::ostream &log)
  {
    return deposition_test::run(cooling_scene + extra, log);
  }
} // namespace

int
main()
{
  dealii::MultithreadInfo::set_thread_limit(1);
  std::ostringstream log;
  run("subsection output\n set directory = full\nend\n", log);

  // The history: time and the (uniform) temperature of every step.
  surfin::thermal::SurfaceHeatLoss        loss; // the baseplate's, the default
  const materials::PhaseMixtureParameters material;
  const double                            rho_c =
    material.solid.density * material.solid.specific_heat_capacity;
  const double  area_over_perimeter = 0.5 / std::sqrt(2.0);
  std::ifstream history("full/history.csv");
  std::string   line;
  std::getline(history, line);
  double       worst = 0.0, spread = 0.0;
  unsigned int rows = 0;
  std::cout << "time (ms), temperature (C), t(T) (ms), relative error"
            << std::endl;
  while (std::getline(history, line))
    {
      std::vector<double> values;
      std::stringstream   row(line);
      for (std::string entry; std::getline(row, entry, ',');)
        values.push_back(std::stod(entry));
      // The mean of the extremes: the element is uniform to below 0.1 K
      // (checked).
      const double t = values[1], theta = 0.5 * (values[8] + values[9]);
      spread             = std::max(spread, values[9] - values[8]);
      const double t_ref = test_tools::lumped_cooling_time(
        theta, 1000.0, rho_c, area_over_perimeter, loss);
      const double error = (t - t_ref) / t_ref;
      worst              = std::max(worst, std::abs(error));
      if (++rows % 160 == 0)
        std::cout << std::fixed << std::setprecision(0) << std::setw(6) << t
                  << std::setprecision(2) << std::setw(9) << theta
                  << std::setw(10) << std::setprecision(1) << t_ref
                  << std::scientific << std::setprecision(2) << std::setw(11)
                  << error << std::defaultfloat << std::endl;
    }
  std::cout << "steps: " << rows << std::endl
            << "largest temperature difference in the element below 0.1 K: "
            << (spread < 0.1 ? "yes" : "NO") << std::endl
            << "time within 0.5 % of t(T) at every step: "
            << (worst < 5e-3 ? "yes" : "NO") << std::endl;

  // Stop after 40 steps, resume.
  run("subsection output\n set directory = resumed\nend\n"
      "subsection time\n set stop after steps = 40\nend\n",
      log);
  run("subsection output\n set directory = resumed\nend\n"
      "subsection restart\n set resume = true\nend\n",
      log);
  std::cout << "resumed run writes the uninterrupted history: "
            << (test_tools::same_file_content("full/history.csv",
                                              "resumed/history.csv")
                  ? "yes"
                  : "NO")
            << std::endl;

  // Bad input.
  try
    {
      run("subsection time\n set initial time step = 10\nend\n", log);
      std::cout << "initial time step above the maximum: NOT refused"
                << std::endl;
    }
  catch (const InputError &error)
    {
      std::cout << "refused: " << error.what() << std::endl;
    }
}
