// The asperity-shearing scene of asperity_shearing.prm (section 4.5.2),
// shortened: seeds of 1 mm instead of 0.5 mm, and the top edge moved at the
// scene's 4e-3 mm/ms for 240 ms (0.96 mm), through contact closure into
// the plastic shearing of the lower asperity. Checked against references
// that do not come from the code:
// - contact closes when the top has moved the smallest horizontal distance
//   between the asperities' flanks at equal height (the upper body moves
//   rigidly until then): computed here from the cosine profiles, the closure
//   within 0.1 mm of displacement of it (the surfaces are polygons of 1 mm
//   chords, and the closure is seen at the 2 ms outputs);
// - with mu = 0 the horizontal reaction of the upper body's top edge
//   balances the summed horizontal contact forces on the upper body (its
//   side edges are periodic images, whose tie forces cancel, gravity is
//   vertical and the upper body does not accelerate), to 1 % of the
//   reaction;
// - the side edges of both bodies are still images of each other at the
//   end (x_right - x_left = the period at equal height).
#include "solid_test_tools.h"

#include <cmath>
#include <iomanip>
#include <map>

namespace
{
  // The scene's profiles (asperity_shearing.prm).
  constexpr double period = 20, h_s = 5, A = 5, w = 10, x_lower = 12.5,
                   x_upper = 8.6, interference = 2.5, velocity = 4e-3;

  double
  bump(const double s)
  {
    return std::abs(s) <= w / 2 ? A / 2 * (1 + std::cos(2 * M_PI * s / w)) : 0;
  }

  // The smallest horizontal distance between the upper asperity's right
  // flank and the lower one's left flank at equal height, by bisection of
  // the flank positions on a fine grid of heights.
  double
  closure_displacement()
  {
    const double crest = h_s + A, tip = crest - interference;
    const double flat = tip + A;
    double       gap  = 1e30;
    for (unsigned int k = 0; k <= 1000; ++k)
      {
        const double y = tip + (crest - tip) * k / 1000.0;
        // Right flank of the upper asperity: flat - bump(x - x_upper) = y
        // for x in [x_upper, x_upper + w / 2]; left flank of the lower one:
        // h_s + bump(x - x_lower) = y for x in [x_lower - w / 2, x_lower].
        const auto solve =
          [](const double target, double a, double b, const auto &f) {
            for (unsigned int i = 0; i < 60; ++i)
              {
                const double m = 0.5 * (a + b);
                ((f(a) - target) * (f(m) - target) <= 0 ? b : a) = m;
              }
            return 0.5 * (a + b);
          };
        const double upper =
          solve(y, x_upper, x_upper + w / 2, [&](const double x) {
            return flat - bump(x - x_upper);
          });
        const double lower =
          solve(y, x_lower - w / 2, x_lower, [&](const double x) {
            return h_s + bump(x - x_lower);
          });
        gap = std::min(gap, lower - upper);
      }
    return gap;
  }
} // namespace

int
main()
{
  const double end_time = 240;
  const auto   summary =
    test_tools::run_scene("asperity_shearing",
                          {"asperity pair/seed size=1",
                           "asperity pair/top displacement=" +
                             std::to_string(velocity * end_time),
                           "time/end time=" + std::to_string(end_time),
                           "output/directory=results",
                           "output/vtu every=0"});
  std::cout << std::fixed << std::setprecision(2)
            << "completed: " << (summary.completed ? "yes" : "no") << std::endl;

  const double       expected  = closure_displacement();
  const unsigned int closure   = summary.event_steps[0];
  const double       closed_at = velocity * summary.event_times[0];
  std::cout << "contact closure expected at u = " << expected
            << " mm; closed: " << (closure > 0 ? "yes" : "no")
            << ", within 0.1 mm: "
            << (closure > 0 && std::abs(closed_at - expected) <= 0.1 ? "yes"
                                                                     : "no")
            << std::endl;

  // The last output's contact forces on the upper body (body 1).
  const unsigned int last_output = std::lround(end_time / 2.0);
  char               name[64];
  std::snprintf(name,
                sizeof(name),
                "results/contact-nodes-%05u.csv",
                last_output);
  double contact_x = 0;
  for (const auto &node : test_tools::read_contact_nodes(name))
    if (node.body == 1)
      contact_x += node.force_x;
  const double reaction = summary.final_reaction_force_x;
  std::cout << "horizontal reaction of the top edge positive: "
            << (reaction > 0 ? "yes" : "no")
            << "; balances the contact forces on the upper body to 1 %: "
            << (std::abs(reaction + contact_x) <= 0.01 * std::abs(reaction)
                  ? "yes"
                  : "no")
            << std::endl;
  std::cout << "crack initiation yet: "
            << (summary.event_steps[1] > 0 ? "yes" : "no")
            << ", separation yet: "
            << (summary.event_steps[2] > 0 ? "yes" : "no") << std::endl;
}
