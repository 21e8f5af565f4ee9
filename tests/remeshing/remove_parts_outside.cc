// Parts of a body that have left the modelled region (remove_parts_outside):
// two strips of 10 x 2 squares, split in two triangles each, one in [0, 1] x
// [0, 0.2] and one (a "chip") in [1.2, 2.2] x [0, 0.2]. The box x in [0, 1]
// keeps the first strip only: its 40 cells and its one boundary loop of
// 24 edges; a box that the chip still touches by one point keeps both; a
// box that neither touches removes everything; an infinite box nothing.
#include <surfin/remeshing/point_cloud.h>

#include <iostream>
#include <limits>

using namespace surfin::remeshing;

int
main()
{
  std::vector<Point2>                      X;
  std::vector<std::array<unsigned int, 3>> cells;
  for (const double x0 : {0.0, 1.2})
    {
      const unsigned int first = X.size();
      for (unsigned int j = 0; j <= 2; ++j)
        for (unsigned int i = 0; i <= 10; ++i)
          X.emplace_back(x0 + 0.1 * i, 0.1 * j);
      for (unsigned int j = 0; j < 2; ++j)
        for (unsigned int i = 0; i < 10; ++i)
          {
            const unsigned int a = first + 11 * j + i, b = a + 1, c = a + 11,
                               d = c + 1;
            cells.push_back({{a, b, d}});
            cells.push_back({{a, d, c}});
          }
    }
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto &[name, x_range, y_range] :
       {std::tuple<const char *, std::array<double, 2>, std::array<double, 2>>{
          "x in [0, 1]", {{0.0, 1.0}}, {{-inf, inf}}},
        {"x in [0, 1.2] (the chip's first point on its edge)",
         {{0.0, 1.2}},
         {{-inf, inf}}},
        {"y in [1, 2]", {{-inf, inf}}, {{1.0, 2.0}}},
        {"everywhere", {{-inf, inf}}, {{-inf, inf}}}})
    {
      Mesh mesh;
      mesh.cells = cells;
      extract_boundary(mesh);
      const unsigned int parts_before = n_connected_parts(mesh);
      const unsigned int removed =
        remove_parts_outside(X, x_range, y_range, mesh);
      std::cout << name << ": parts " << parts_before << " -> "
                << n_connected_parts(mesh) << ", cells removed " << removed
                << ", cells left " << mesh.cells.size() << ", boundary edges "
                << mesh.boundary_edges.size() << ", loops "
                << (mesh.loop_starts.empty() ? 0 : mesh.loop_starts.size() - 1)
                << std::endl;
    }
}
