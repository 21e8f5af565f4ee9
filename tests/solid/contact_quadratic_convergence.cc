// Newton's iteration converges quadratically once the contact active set no
// longer changes (issue check "with mu = 0 ... Newton converges
// quadratically with an active set that does not change"). The NAFEMS
// cylinder roller of hertz_cylinder.prm (frictionless, TRI3 and P1P1, FEM)
// in steps of an eighth of the load, every tangent factorised (no GMRES with
// reused factors, whose last solve stops at a tenth of the convergence
// threshold by design). In every step, the iterations after the last change
// of the active set are plain Newton iterations (none with a halved
// correction), and each of them satisfies
//   r_{k+1} <= c r_k^2 / r_0,  c = 1000,
// with r_0 the step's first residual, down to the round-off floor (r_{k+1}
// above 1e-12 r_0). Quadratic convergence keeps c r_k / r_0 bounded; a
// linear rate rho needs c = rho r_0 / r_k, which grows without bound (rho =
// 1e-3 fails once r_k < 1e-6 r_0). Measured: c up to about 100 (TRI3) and 260
// (P1P1).
#include "solid_test_tools.h"

#include <regex>

namespace
{
  struct Iteration
  {
    double residual;
    bool   set_changed;
    bool   halved;
  };
} // namespace

int
main()
{
  for (const std::string element : {"TRI3", "P1P1"})
    {
      std::string log;
      test_tools::run_scene("hertz_cylinder",
                            {"discretisation/element=" + element,
                             "time/initial time step=0.125",
                             "nonlinear solver/verbose=true",
                             "nonlinear solver/reuse iterations=0",
                             "output/directory=results_" + element,
                             "output/vtu every=0"},
                            nullptr,
                            &log);

      const std::regex newton_line(
        R"(newton +\d+  \|r_u\| = ([0-9.e+-]+).*contact \d+ active(, set changed)?)");
      std::istringstream     lines(log);
      std::string            line;
      std::vector<Iteration> iterations;
      bool                   halved = false;
      unsigned int           steps = 0, pairs = 0, quadratic = 0;
      while (std::getline(lines, line))
        {
          std::smatch match;
          if (std::regex_search(line, match, newton_line))
            {
              iterations.push_back(
                {std::stod(match[1]), match[2].matched, halved});
              halved = false;
            }
          else if (line.find("correction halved") != std::string::npos)
            halved = true;
          else if (line.find("step at") != std::string::npos)
            iterations.clear(); // a failed step, retried with a smaller dt
          else if (line.rfind("step ", 0) == 0)
            {
              // A converged step: the pairs of successive iterations after
              // the last set change.
              ++steps;
              const double r_0   = iterations.front().residual;
              std::size_t  first = 0;
              for (std::size_t k = 0; k < iterations.size(); ++k)
                if (iterations[k].set_changed || iterations[k].halved)
                  first = k + 1;
              for (std::size_t k = first; k + 1 < iterations.size(); ++k)
                {
                  const double r    = iterations[k].residual,
                               next = iterations[k + 1].residual;
                  if (next <= 1e-12 * r_0)
                    continue;
                  ++pairs;
                  quadratic += next <= 1000.0 * r * r / r_0 ? 1 : 0;
                }
              iterations.clear();
            }
        }
      std::cout << element << ": " << steps << " steps; every Newton "
                << "iteration after the last active-set change above "
                   "round-off has r_{k+1} <= 1000 r_k^2 / r_0: "
                << (pairs > 0 && quadratic == pairs ? "yes" : "no")
                << std::endl;
    }
}
