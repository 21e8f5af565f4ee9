// Material separation (thesis 4.3.3): the notched strip of
// notched_strip.prm on a coarser grid (10 x 20 cells, slot 3 mm high) is
// pulled apart. The alpha shape, with alpha scaled down by the smoothed
// plastic strain, opens the band from the notch root until the strip is in
// two parts: then the top edge carries no load (its part hangs free). Asked:
// the run completes without a failed CDT, the final mesh has two parts, the
// reaction falls from its peak to zero, elements were removed on the way, and
// summary.json reports the crack initiation (the first cell removed by the
// reduced alpha) before the separation (two parts).
// Without the separation the same strip stays in one part.
#include "solid_test_tools.h"

#include <algorithm>

int
main()
{
  for (const bool separation : {true, false})
    {
      std::string log;
      const auto  summary = test_tools::run_scene(
        "notched_strip",
        {"geometry/columns=10",
          "geometry/rows=20",
          "geometry/notch height=3",
          std::string("remeshing/material separation/enable=") +
            (separation ? "true" : "false"),
          "time/end time=0.7",
          "output/directory=results",
          "output/vtu every=0"},
        nullptr,
        &log);
      const auto force =
        test_tools::history_column("results", "reaction_force_y");
      const auto   cells = test_tools::history_column("results", "n_elements");
      const double peak  = *std::max_element(force.begin(), force.end());
      std::size_t  failed_cdt = 0;
      for (std::size_t at = log.find("remeshing failed");
           at != std::string::npos;
           at = log.find("remeshing failed", at + 1))
        ++failed_cdt;
      std::cout << "material separation " << (separation ? "on" : "off")
                << ": completed " << (summary.completed ? "yes" : "no")
                << ", failed CDTs " << failed_cdt << ", parts at the end "
                << summary.n_parts << ", final reaction below 1e-9 of the "
                << "peak: "
                << (std::abs(force.back()) < 1e-9 * peak ? "yes" : "no")
                << ", elements removed: "
                << (cells.back() < cells.front() ? "yes" : "no")
                << "; crack initiation, then separation reported: "
                << (summary.event_steps[1] > 0 &&
                        summary.event_steps[2] > summary.event_steps[1]
                      ? "yes"
                      : "no")
                << std::endl;
    }
}
