// Small helpers shared by the remeshing tests.
#pragma once

#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <iostream>
#include <vector>

namespace remeshing_tests
{
  /// The area of a counter-clockwise mesh.
  inline double
  mesh_area(const std::vector<surfin::remeshing::Point2> &X,
            const surfin::remeshing::Mesh                &mesh)
  {
    double area = 0;
    for (const auto &cell : mesh.cells)
      {
        const auto &a = X[cell[0]], &b = X[cell[1]], &c = X[cell[2]];
        area +=
          0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
      }
    return area;
  }

  /// Boundary loops as "a->b ..." with " |" between loops.
  inline void
  print_boundary(const std::vector<std::array<unsigned int, 2>> &edges,
                 const std::vector<unsigned int>                &loop_starts)
  {
    for (unsigned int k = 0; k + 1 < loop_starts.size(); ++k)
      {
        std::cout << (k > 0 ? " |" : "");
        for (unsigned int e = loop_starts[k]; e < loop_starts[k + 1]; ++e)
          std::cout << ' ' << edges[e][0] << "->" << edges[e][1];
      }
    std::cout << std::endl;
  }
} // namespace remeshing_tests
