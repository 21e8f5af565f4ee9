// The common mesh of baseplate and stream points with the three connection
// zone methods of section 5.2. The plate is a grid of 0.025 mm points with
// its top at y = 0; the stream a grid of 0.0125 mm points whose bottom is
// the parabola y = 0.004 + 0.2 x^2 mm above it, so that its gap to the
// plate grows from 0.004 mm at the centre line x = 0 and passes h_gap =
// 0.0125 mm at x = sqrt(0.0085 / 0.2) = 0.206 mm, with a bump of 0.012 mm
// at x = 0.1 mm behind that front (a pocket the melt has not filled yet,
// as in figure 5.5 c). Checked:
// - the element groups of (5.46), and that a point of neither group is an
//   error;
// - threshold: no connection corner above h_gap, the front (the farthest
//   connection corner from the centre line) within one plate spacing of
//   0.206 mm, and a hole at the bump;
// - progression: the threshold elements plus alpha-test elements behind
//   the front, none beyond it, and the hole closed (one boundary loop);
// - reduced alpha: a thinner zone than the standard alpha would give.
#include <surfin/remeshing/connection_zone.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
  struct Zone
  {
    unsigned int n_connection = 0, n_loops = 0;
    double       front = 0.0, highest = -1.0;
  };

  Zone
  measure(const std::vector<Point2>       &X,
          const std::vector<unsigned int> &group,
          const Mesh                      &mesh)
  {
    Zone zone;
    zone.n_loops = mesh.loop_starts.size() - 1;
    for (const auto &cell : mesh.cells)
      if (element_group(cell, group) == ElementGroup::connection)
        {
          ++zone.n_connection;
          for (const unsigned int p : cell)
            {
              zone.front   = std::max(zone.front, std::abs(X[p][0]));
              zone.highest = std::max(zone.highest, X[p][1]);
            }
        }
    return zone;
  }
} // namespace

int
main()
{
  std::vector<Point2>       X;
  std::vector<unsigned int> group;
  for (unsigned int i = 0; i <= 40; ++i)
    for (unsigned int j = 0; j <= 8; ++j)
      {
        X.emplace_back(0.025 * i, -0.025 * j);
        group.push_back(plate_group);
      }
  for (unsigned int i = 0; i <= 32; ++i)
    {
      const double x = 0.0125 * i;
      const double bottom =
        0.004 + 0.2 * x * x + 0.012 * std::exp(-std::pow((x - 0.1) / 0.02, 2));
      for (unsigned int j = 0; j <= 6; ++j)
        {
          X.emplace_back(x, bottom + 0.0125 * j);
          group.push_back(stream_group);
        }
    }

  std::cout << "element groups (5.46): plate "
            << static_cast<unsigned int>(element_group({{0, 1, 2}}, group))
            << ", stream "
            << static_cast<unsigned int>(
                 element_group({{X.size() - 1, X.size() - 2, X.size() - 3}},
                               group))
            << ", connection "
            << static_cast<unsigned int>(element_group(
                 {{0, 1, static_cast<unsigned int>(X.size() - 1)}}, group))
            << std::endl;
  {
    std::vector<unsigned int> wrong = group;
    wrong[0]                        = 0;
    try
      {
        element_group({{0, 1, 2}}, wrong);
        std::cout << "group 0 accepted (wrong)" << std::endl;
      }
    catch (const std::invalid_argument &error)
      {
        std::cout << error.what() << std::endl;
      }
  }

  AlphaShapeParameters alpha_shape;
  alpha_shape.alpha       = 1.4;
  alpha_shape.length_mode = CharacteristicLength::constant;
  alpha_shape.l_char      = 0.025;
  ConnectionZoneParameters connection;
  connection.gap_height       = 0.0125;
  connection.surface_height   = 0.0;
  connection.centre_line      = 0.0;
  const double expected_front = std::sqrt((0.0125 - 0.004) / 0.2);

  // Standard alpha everywhere: the reference for the thickness.
  connection.method        = ConnectionZoneParameters::Method::reduced_alpha;
  connection.reduced_alpha = alpha_shape.alpha;
  const Zone standard =
    measure(X,
            group,
            generate_connected_mesh(X, group, {}, alpha_shape, connection, {}));
  connection.reduced_alpha = 0.7;
  const Zone reduced =
    measure(X,
            group,
            generate_connected_mesh(X, group, {}, alpha_shape, connection, {}));
  connection.method = ConnectionZoneParameters::Method::threshold;
  const Mesh threshold_mesh =
    generate_connected_mesh(X, group, {}, alpha_shape, connection, {});
  const Zone threshold = measure(X, group, threshold_mesh);
  connection.method    = ConnectionZoneParameters::Method::progression;
  const Mesh progression_mesh =
    generate_connected_mesh(X, group, {}, alpha_shape, connection, {});
  const Zone progression = measure(X, group, progression_mesh);

  const auto print = [](const char *name, const Zone &zone) {
    std::cout << name << ": " << zone.n_connection
              << " connection elements, front at x = " << zone.front
              << " mm, highest corner y = " << zone.highest << " mm, "
              << zone.n_loops << " boundary loops" << std::endl;
  };
  print("standard alpha 1.4", standard);
  print("reduced alpha 0.7", reduced);
  print("threshold", threshold);
  print("progression", progression);

  std::cout << "threshold: corners at most h_gap above the plate: "
            << (threshold.highest <= 0.0125 ? "yes" : "NO") << std::endl
            << "threshold: front within 0.025 mm of " << expected_front
            << " mm: "
            << (std::abs(threshold.front - expected_front) <= 0.025 ? "yes"
                                                                    : "NO")
            << std::endl
            << "threshold: a hole at the bump: "
            << (threshold.n_loops > 1 ? "yes" : "NO") << std::endl;
  bool contains = true;
  for (const auto &cell : threshold_mesh.cells)
    contains = contains && std::find(progression_mesh.cells.begin(),
                                     progression_mesh.cells.end(),
                                     cell) != progression_mesh.cells.end();
  std::cout << "progression: keeps every threshold element: "
            << (contains ? "yes" : "NO") << ", adds elements behind the front: "
            << (progression.n_connection > threshold.n_connection ? "yes"
                                                                  : "NO")
            << ", none beyond it: "
            << (progression.front <= threshold.front ? "yes" : "NO")
            << ", closed: " << (progression.n_loops == 1 ? "yes" : "NO")
            << std::endl
            << "reduced alpha: fewer connection elements than alpha 1.4: "
            << (reduced.n_connection < standard.n_connection ? "yes" : "NO")
            << std::endl;
}
