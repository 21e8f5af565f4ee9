// The asperity-shearing scene of asperity_shearing.prm (section 4.5.2) as
// shipped (seeds of 0.5 mm, P1P1, self-contact on), to 850 ms (the top edge
// moved 3.4 mm at the scene's 4e-3 mm/ms): the whole course of figure 4.28
// up to the chip leaving the cut-out. Asked, in this order: contact closure,
// crack initiation (the first cell removed by the reduced alpha),
// separation (a second part of the substrate with at least 1 % of the
// cells), self-contact (an active contact element between two points of
// the substrate: the chip on the crack face it came from), and the chip
// removed once it has left the cut-out (x in [0, 20]), so that the run ends
// with the two bodies. The upper body's horizontal reaction rises to its
// plateau and falls to zero with the separation: frictionless bodies touch
// no more once the chip is gone (the references of figure 4.28's course).
// No remesh fails on the way.
#include "solid_test_tools.h"

#include <algorithm>

int
main()
{
  const double end_time = 850;
  std::string  log;
  const auto   summary =
    test_tools::run_scene("asperity_shearing",
                          {"asperity pair/top displacement=" +
                             std::to_string(4e-3 * end_time),
                           "time/end time=" + std::to_string(end_time),
                           "output/directory=results",
                           "output/vtu every=0"},
                          nullptr,
                          &log);
  std::cout << "completed: " << (summary.completed ? "yes" : "no") << std::endl;
  bool in_order = true;
  for (unsigned int e = 0; e < summary.event_steps.size(); ++e)
    {
      std::cout << surfin::solid::RunSummary::event_names[e] << ": "
                << (summary.event_steps[e] > 0 ? "yes" : "no") << std::endl;
      in_order =
        in_order && summary.event_steps[e] > 0 &&
        (e == 0 || summary.event_steps[e] > summary.event_steps[e - 1]);
    }
  std::cout << "events in the order of the scene: " << (in_order ? "yes" : "no")
            << std::endl;
  std::cout << "the chip left the cut-out and was removed: "
            << (log.find("has left the cut-out") != std::string::npos ? "yes"
                                                                      : "no")
            << "; parts at the end: " << summary.n_parts << std::endl;
  std::cout << "failed remeshes: "
            << (log.find("remeshing failed") != std::string::npos ? "some"
                                                                  : "none")
            << std::endl;

  const auto force  = test_tools::history_column("results", "reaction_force_x");
  const auto times  = test_tools::history_column("results", "time");
  const double peak = *std::max_element(force.begin(), force.end());
  double       after = 0;
  for (std::size_t k = 0; k < force.size(); ++k)
    if (times[k] >= summary.event_times[2] + 50)
      after = std::max(after, std::abs(force[k]));
  std::cout << "horizontal reaction: peak above 200 N/mm: "
            << (peak > 200 ? "yes" : "no")
            << "; from 50 ms after the separation below 1e-6 of the peak: "
            << (after < 1e-6 * peak ? "yes" : "no") << std::endl;
}
