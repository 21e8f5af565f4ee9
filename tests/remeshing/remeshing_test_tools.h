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

  /// One body of two blocks, the upper one 1 % of an element above the
  /// lower one: [0, 1]^2 on 10 x 10 cells and [0, 1] x [1.001, 2.001] on
  /// 11 x 11, with their canonical mesh and boundary. Returns the index of
  /// the upper block's first point.
  inline unsigned int
  two_blocks_of_one_body(std::vector<surfin::remeshing::Point2> &X,
                         std::vector<unsigned int>              &body,
                         surfin::remeshing::Mesh                &mesh)
  {
    add_block(X, body, mesh, 0.0, 0.0, 1.0, 10, 0);
    const unsigned int first_upper = X.size();
    add_block(X, body, mesh, 0.0, 1.001, 1.0, 11, 0);
    surfin::remeshing::canonicalize(mesh, X);
    surfin::remeshing::extract_boundary(mesh);
    return first_upper;
  }

  /// The cells of @p mesh with points below and from @p first_upper on.
  inline unsigned int
  n_cells_joining(const surfin::remeshing::Mesh &mesh,
                  const unsigned int             first_upper)
  {
    unsigned int joining = 0;
    for (const auto &cell : mesh.cells)
      {
        unsigned int upper = 0;
        for (const unsigned int p : cell)
          upper += p >= first_upper ? 1 : 0;
        joining += upper > 0 && upper < 3 ? 1 : 0;
      }
    return joining;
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
