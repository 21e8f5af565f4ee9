// Small helpers shared by the remeshing tests.
#pragma once

#include <surfin/remeshing/alpha_shape_mesher.h>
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

  /// Adds a block [x0, x0 + w] x [y0, y0 + w] of n x n cells (each square
  /// cut into two triangles), its points in body @p b.
  inline void
  add_block(std::vector<surfin::remeshing::Point2> &X,
            std::vector<unsigned int>              &body,
            surfin::remeshing::Mesh                &mesh,
            const double                            x0,
            const double                            y0,
            const double                            w,
            const unsigned int                      n,
            const unsigned int                      b)
  {
    std::vector<surfin::remeshing::Point2> block;
    for (unsigned int j = 0; j <= n; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        block.emplace_back(x0 + w * i / n, y0 + w * j / n);
    surfin::remeshing::AlphaShapeParameters all;
    all.alpha = 1e30;
    const surfin::remeshing::Mesh own =
      surfin::remeshing::generate_alpha_shape_mesh(block, {}, all, {});
    const auto offset = X.size();
    for (const auto &p : block)
      {
        X.push_back(p);
        body.push_back(b);
      }
    for (auto cell : own.cells)
      {
        for (auto &v : cell)
          v += offset;
        mesh.cells.push_back(cell);
      }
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
