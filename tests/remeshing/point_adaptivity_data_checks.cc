// The data checks of section 4.3.1 for meshes with holes, cracks and pinch
// points, and the other rules that keep removal from breaking the
// boundary, on hand-made meshes. l_seed = 1 unless said otherwise:
// r_c^max = 1.1547, l_ed^min = 0.4, r_c^min = 0.404.
//
// A. "Star": the equilateral triangle (0, 1, 2) of side 1 with a flap on
//    each edge (right angle at the apex, r_c = 0.5). All three corners of
//    the central triangle are boundary points, but none of its edges is a
//    boundary edge (like a triangle between holes). l_seed = 0.47: r_c^max
//    = 0.5427, between the flaps' 0.5 and the central 1/sqrt(3) = 0.577.
//    Expected: the central triangle is skipped, nothing inserted.
// B. 3 x 3 grid, spacing 1, with the diagonals 1-3, 1-5, 5-7, 3-7 (a
//    diamond around the interior point 4), l_seed = 0.5 (r_c^max = 0.577,
//    every triangle has r_c = 0.707). The four diamond triangles have two
//    boundary points but no boundary edge: a point in their centroids
//    (4.3.1; Algorithm 1 alone would look for a boundary edge). The four
//    corner triangles get a point on their longest boundary edge.
// C. A strip of width 0.1: points (0,0), (1,0), (2,0), (0,0.1), (1,0.1),
//    (2,0.1); the left side is tagged (bit 3) on both of its points. Short
//    edges: the left side (a boundary edge, but (0,0) is a corner between
//    the tagged left side and the untagged bottom: protected), the chord
//    (1,0)-(1,0.1) (two boundary points, not a boundary edge: hole check)
//    and the untagged right side (collapsed to (2,0.05)).
// D. Two triangles touching in the vertex (0,0) (a pinch point with four
//    boundary edges); both short edges at it fail the hole check.
// E. A single triangle with a short edge: collapsing it would leave a loop
//    of two edges (conflict).
// F. The grid of B scaled to spacing 0.3 < l_ed^min: a mesh that is well
//    shaped but finer than the removal length. Its 12 grid edges are short,
//    but all triangles have r_c = 0.212 < r_c^min, so (2.63) keeps every
//    one of them (the diagonals, 0.424, are not short).

#include <surfin/remeshing/point_adaptivity.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
  void
  run(const std::vector<Point2>                      &points,
      const std::vector<std::array<unsigned int, 3>> &cells,
      const std::vector<std::uint8_t>                &tags,
      const double                                    l_seed)
  {
    PointCloud cloud;
    for (unsigned int i = 0; i < points.size(); ++i)
      cloud.add_point(points[i], tags.empty() ? 0 : tags[i]);
    Mesh mesh;
    mesh.cells = cells;
    canonicalize(mesh, cloud.X);
    extract_boundary(mesh);

    PointAdaptivityParameters parameters;
    parameters.enable = true;
    parameters.l_seed = l_seed;
    const PointAdaptivityResult result =
      adapt_points(cloud, mesh, {}, parameters);
    std::cout << "  inserted " << result.n_inserted_in_cells << " in cells, "
              << result.n_inserted_on_boundary
              << " on the boundary; skipped: no boundary edge "
              << result.n_insertions_skipped_no_boundary_edge << ", short edge "
              << result.n_insertions_skipped_short_edge << std::endl
              << "  collapsed " << result.n_edges_collapsed
              << ", inside points removed " << result.n_inside_points_removed
              << "; skipped: (2.63) " << result.n_removals_skipped_termination
              << ", protected " << result.n_removals_skipped_protected
              << ", hole check " << result.n_removals_skipped_hole_check
              << ", conflict " << result.n_removals_skipped_conflict
              << std::endl;
    for (unsigned int i = result.n_points_before - result.n_removed();
         i < cloud.size();
         ++i)
      std::cout << "  new point " << cloud.X[i] << ", tags "
                << static_cast<unsigned int>(cloud.boundary_tags[i])
                << std::endl;
    std::cout << "  boundary:";
    remeshing_tests::print_boundary(result.boundary_edges, result.loop_starts);
  }
} // namespace

int
main()
{
  try
    {
      std::cout << "A. star" << std::endl;
      {
        const double s = std::sqrt(3.) / 2;
        // Corners 0, 1, 2; flap apexes 3, 4, 5 at distance 1/2 from the
        // midpoints of the edges, outwards.
        const Point2        a(0, 0), b(1, 0), c(0.5, s);
        const Point2        centre(0.5, s / 3);
        std::vector<Point2> points = {a, b, c};
        for (const auto &[p, q] : {std::pair(a, b), {b, c}, {c, a}})
          {
            const Point2 m = 0.5 * (p + q);
            points.push_back(m + 0.5 * (m - centre) / (m - centre).norm());
          }
        run(points,
            {{{0, 1, 2}}, {{0, 3, 1}}, {{1, 4, 2}}, {{2, 5, 0}}},
            {},
            0.47);
      }

      const std::vector<std::array<unsigned int, 3>> diamond = {{{0, 1, 3}},
                                                                {{1, 4, 3}},
                                                                {{1, 2, 5}},
                                                                {{1, 5, 4}},
                                                                {{5, 8, 7}},
                                                                {{5, 7, 4}},
                                                                {{3, 4, 7}},
                                                                {{3, 7, 6}}};
      std::vector<Point2>                            grid;
      for (unsigned int j = 0; j < 3; ++j)
        for (unsigned int i = 0; i < 3; ++i)
          grid.emplace_back(i, j);

      std::cout << "B. diamond" << std::endl;
      run(grid, diamond, {}, 0.5);

      std::cout << "C. thin strip" << std::endl;
      run({Point2(0, 0),
           Point2(1, 0),
           Point2(2, 0),
           Point2(0, 0.1),
           Point2(1, 0.1),
           Point2(2, 0.1)},
          {{{0, 1, 3}}, {{1, 4, 3}}, {{1, 2, 4}}, {{2, 5, 4}}},
          {8, 0, 0, 8, 0, 0},
          1);

      std::cout << "D. pinch point" << std::endl;
      run({Point2(0, 0),
           Point2(0.15, -1),
           Point2(0.3, 0),
           Point2(-0.15, 1),
           Point2(-0.3, 0)},
          {{{0, 1, 2}}, {{0, 3, 4}}},
          {},
          1);

      std::cout << "E. single triangle" << std::endl;
      run({Point2(0, 0), Point2(0.15, -1), Point2(0.3, 0)},
          {{{0, 1, 2}}},
          {},
          1);

      std::cout << "F. fine grid" << std::endl;
      for (auto &x : grid)
        x *= 0.3;
      run(grid, diamond, {}, 1);
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
