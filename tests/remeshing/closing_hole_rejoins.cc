// A hole inside the previous body whose sides a step moves into each other
// closes in the next mesh instead of stopping the run: the rectangle
// [0, 4] x [0, 2] with a thin hexagonal hole (area 0.13) between (1, 1) and
// (3, 1), its sides at y = 1 +- 0.05 for 1.7 <= x <= 2.3. The alpha test
// keeps every triangle, so the areas are those of the regions kept.
// (1) The hole as it is: area 8 - 0.13 = 7.87, two boundary loops.
// (2) Its top and bottom sides swapped, so that its loop turns round
//     without crossing itself: the overlap is material, area 8, one loop.
// (3) One top corner pushed through the bottom side to (2.3, 0.9): the loop
//     crosses itself at (2.1, 0.95), which the CDT cannot take. The
//     crossing edges are left out; the part of the hole right of the
//     crossing (where top and bottom overlap) becomes material, the left
//     lobe (area 0.055) stays open, up to the triangles that straddle it:
//     no failure, and an area between 7.87 and 8.
// (4) The same crossing constraints on the convex hull (no body to go by)
//     are still rejected.
#include <surfin/remeshing/alpha_shape_mesher.h>

#include <iostream>
#include <stdexcept>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
  double
  mesh_and_report(const std::string &name, const std::vector<Point2> &X)
  {
    // Outer loop counter-clockwise, the hole clockwise: the body on the
    // left of every edge.
    const std::vector<std::array<unsigned int, 2>> boundary = {{{0, 4}},
                                                               {{4, 1}},
                                                               {{1, 2}},
                                                               {{2, 5}},
                                                               {{5, 3}},
                                                               {{3, 0}},
                                                               {{6, 11}},
                                                               {{11, 10}},
                                                               {{10, 9}},
                                                               {{9, 8}},
                                                               {{8, 7}},
                                                               {{7, 6}}};
    AlphaShapeParameters                           keep_all;
    keep_all.alpha  = 1e6;
    keep_all.l_char = 1;
    const Mesh mesh = generate_alpha_shape_mesh(
      X, boundary, keep_all, {}, MeshRegion::inside_constraints);
    const double area = remeshing_tests::mesh_area(X, mesh);
    std::cout << name << ": area " << area << ", boundary loops "
              << mesh.loop_starts.size() - 1 << std::endl;
    return area;
  }
} // namespace

int
main()
{
  std::vector<Point2> X = {Point2(0, 0),
                           Point2(4, 0),
                           Point2(4, 2),
                           Point2(0, 2),
                           Point2(2, 0),
                           Point2(2, 2),
                           Point2(1, 1),
                           Point2(1.7, 0.95),
                           Point2(2.3, 0.95),
                           Point2(3, 1),
                           Point2(2.3, 1.05),
                           Point2(1.7, 1.05),
                           Point2(1, 0.5),
                           Point2(3, 0.5),
                           Point2(1, 1.5),
                           Point2(3, 1.5)};
  mesh_and_report("open hole (7.87, 2)", X);

  std::vector<Point2> turned = X;
  std::swap(turned[7], turned[11]);
  std::swap(turned[8], turned[10]);
  mesh_and_report("hole turned round (8, 1)", turned);

  std::vector<Point2> crossed = X;
  crossed[10]                 = Point2(2.3, 0.9);
  const double area           = mesh_and_report("hole crossed", crossed);
  std::cout << "  area between the open hole's 7.87 and 8: "
            << (area > 7.87 && area <= 8 ? "yes" : "no") << std::endl;

  try
    {
      AlphaShapeParameters keep_all;
      keep_all.alpha  = 1e6;
      keep_all.l_char = 1;
      generate_alpha_shape_mesh(crossed, {{{11, 10}}, {{8, 7}}}, keep_all, {});
      std::cout << "convex hull with crossing edges: not rejected" << std::endl;
    }
  catch (const std::runtime_error &error)
    {
      std::cout << "convex hull with crossing edges: rejected (" << error.what()
                << ")" << std::endl;
    }
  return 0;
}
