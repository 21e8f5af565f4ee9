// time/maximum step deformation: the next dt is at most the one at which the
// largest cell deformation of a step, |F_step - I|, extrapolated linearly
// from the last step, reaches the limit. The elliptical stream on twice the
// thesis' seeds through its impact (to 0.1 ms, TRI3) without and with a
// limit of 0.1: with it, every dt that follows a step obeys the rule (or is
// cut to an output time), and the falling stream, which moves rigidly, is
// not held back before the impact. Both runs are printed with their retried
// steps; the bead's height and half width agree within 2 % (the limit
// changes the path, not the physics).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "deposition_test_tools.h"

namespace
{
  std::map<std::string, std::vector<double>>
  run(const std::string &directory, const double limit)
  {
    std::ostringstream text;
    text << "include " << deposition_test::scene_file("elliptical_stream")
         << R"(
subsection scene
  subsection geometry
    set stream seed       = 0.025
    set plate fine seed   = 0.05
    set plate coarse seed = 0.1
    set plate depth       = 0.4
    set fine depth        = 0.2
  end
end
subsection remeshing
  subsection connection zone
    set gap height = 0.025
  end
  subsection point adaptivity
    set l_seed = 0.025
  end
end
subsection time
  set end time        = 0.1
  set output interval = 0.025
  set maximum step deformation = )"
         << limit << R"(
end
subsection output
  set directory    = )"
         << directory << R"(
  set vtu every    = 0
  set print timing = false
end
)";
    std::ostringstream log;
    deposition_test::run(text.str(), log);
    return deposition_test::read_history(directory);
  }
} // namespace


int
main()
{
  const double limit = 0.1;
  const auto   free  = run("free", 0.0);
  const auto   held  = run("limited", limit);

  std::cout << std::fixed << std::setprecision(4);
  for (const auto &[name, h] :
       {std::pair{"no limit", &free}, std::pair{"limit 0.1", &held}})
    {
      const auto  &c       = *h;
      const size_t last    = c.at("step").size() - 1;
      double       largest = 0.0;
      for (const double d : c.at("step_deformation"))
        largest = std::max(largest, d);
      std::cout << name << ": " << last + 1 << " steps, "
                << static_cast<int>(c.at("n_rollbacks")[last])
                << " retried, largest step "
                << "deformation " << largest << ", bead half width "
                << c.at("bead_half_width")[last] << " mm, height "
                << c.at("bead_height")[last] << " mm" << std::endl;
    }

  // The rule, step by step: dt_k+1 <= dt_k limit / deformation_k, unless
  // the step ends on an output time (a multiple of 0.025 ms) or at the end.
  const auto  &dt          = held.at("dt");
  const auto  &time        = held.at("time");
  const auto  &deformation = held.at("step_deformation");
  unsigned int n_limited = 0, n_violations = 0;
  for (std::size_t k = 0; k + 1 < dt.size(); ++k)
    {
      const double bound = dt[k] * limit / deformation[k];
      if (bound >= 2.0 * dt[k])
        continue;
      ++n_limited;
      const double end_on_output =
        std::abs(std::round(time[k + 1] / 0.025) * 0.025 - time[k + 1]);
      if (dt[k + 1] > bound * (1.0 + 1e-9) && end_on_output > 1e-12)
        ++n_violations;
    }
  std::cout << "steps whose successor the limit bounded: " << n_limited
            << ", successors above the bound: " << n_violations << std::endl;

  // Before the impact the stream falls rigidly: no cell deforms.
  std::cout << "deformation of the first step (free fall) below 1e-6: "
            << (deformation[0] < 1e-6 ? "yes" : "no") << std::endl;

  const std::size_t a = free.at("step").size() - 1,
                    b = held.at("step").size() - 1;
  const double width_change =
    held.at("bead_half_width")[b] / free.at("bead_half_width")[a] - 1.0;
  const double height_change =
    held.at("bead_height")[b] / free.at("bead_height")[a] - 1.0;
  std::cout << "bead with the limit against without: half width " << std::fixed
            << std::setprecision(2) << 100 * width_change << " %, height "
            << 100 * height_change << " %"
            << (std::abs(width_change) < 0.02 && std::abs(height_change) < 0.02
                  ? " (within 2 %)"
                  : " (error: more than 2 %)")
            << std::endl;
}
