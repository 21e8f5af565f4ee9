// The local characteristic length (2.55) keeps the coarse triangles of a
// graded point cloud that the alpha test with a constant l_char removes.
//
// The cloud covers [0,2]x[0,1]: the nodes of a fine grid with spacing 1/8 on
// [0,1]x[0,1] (81 points) and of a coarse grid with spacing 1/4 on
// x = 1.25 ... 2 (20 points). Its Delaunay triangulation covers the
// rectangle: 128 fine triangles (circumradius r = 0.0884), 24 coarse
// (r = 0.1768) and, in the strip 1 <= x <= 1.25, per coarse row interval two
// triangles with two fine corners (r = 0.1398, area 1/64) and one with two
// coarse corners (r = 0.15625), 12 in all; so 164 cells, which Euler's
// formula confirms: 2 V - B - 2 = 2 * 101 - 36 - 2.
//
// The previous mesh is this triangulation (alpha = 1.2 with l_char = 1/4
// keeps everything); d_avg of (2.54) on it is at least 1/8 at a fine point
// and at least 1/4 at a coarse point (every neighbour is that far away).
// - Constant l_char = 1/8, alpha = 1.2 (alpha * l_char = 0.15) keeps the
//   fine triangles and the 8 strip triangles with two fine corners:
//   136 cells, area 1 + 8/64 = 1.125.
// - Local l_char, alpha = 1.2: alpha * l_char is at least 0.15 for fine
//   triangles, 1.2 (1/8 + 1/8 + 1/4)/3 = 0.2 and 1.2 (1/8 + 1/4 + 1/4)/3 =
//   0.25 for strip triangles with one or two coarse corners, and 0.3 for
//   coarse triangles, so all 164 cells stay, area 2.

#include <surfin/remeshing/alpha_shape_mesher.h>

#include <iostream>
#include <vector>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
} // namespace

int
main()
{
  try
    {
      std::vector<Point2> X;
      for (unsigned int j = 0; j <= 8; ++j)
        for (unsigned int i = 0; i <= 8; ++i)
          X.emplace_back(i / 8., j / 8.);
      for (unsigned int j = 0; j <= 4; ++j)
        for (unsigned int i = 1; i <= 4; ++i)
          X.emplace_back(1 + i / 4., j / 4.);
      std::cout << "points: " << X.size() << std::endl;

      AlphaShapeParameters parameters;
      parameters.alpha       = 1.2;
      parameters.length_mode = CharacteristicLength::constant;
      parameters.l_char      = 0.25;
      const Mesh previous    = generate_alpha_shape_mesh(X, {}, parameters, {});
      std::cout << "previous mesh: cells " << previous.cells.size() << ", area "
                << remeshing_tests::mesh_area(X, previous)
                << ", boundary edges " << previous.boundary_edges.size()
                << std::endl;

      const std::vector<double> d_avg = average_neighbour_distance(X, previous);

      parameters.l_char        = 0.125;
      const Mesh constant_mesh = generate_alpha_shape_mesh(
        X, previous.boundary_edges, parameters, d_avg);
      std::cout << "constant l_char: cells " << constant_mesh.cells.size()
                << ", area " << remeshing_tests::mesh_area(X, constant_mesh)
                << std::endl;

      parameters.length_mode = CharacteristicLength::local;
      const Mesh local_mesh  = generate_alpha_shape_mesh(X,
                                                        previous.boundary_edges,
                                                        parameters,
                                                        d_avg);
      std::cout << "local l_char: cells " << local_mesh.cells.size()
                << ", area " << remeshing_tests::mesh_area(X, local_mesh)
                << std::endl
                << "local l_char keeps the previous mesh: "
                << (local_mesh.cells == previous.cells ? "yes" : "no")
                << std::endl;
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
