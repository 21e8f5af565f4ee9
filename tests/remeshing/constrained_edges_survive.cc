// Constrained edges are part of the mesh even where the plain Delaunay
// triangulation has other edges, and crossing constraints are rejected;
// without_self_crossings() leaves out those of a fold of the boundary or of
// one point group.
//
// 1. The thin quadrilateral (-1,0), (1,0), (0,0.25), (0,-0.25): the
//    circumcircle of (-1,0), (1,0), (0,0.25) has centre (0,-1.875) and
//    radius 2.125 and contains (0,-0.25), so the Delaunay diagonal is the
//    short one, 2-3; the canonical cells are [0 3 2] [1 2 3]. With the long
//    diagonal 0-1 constrained the cells are [0 1 2] [0 3 1].
// 2. A strip of two rows of three points between (-2,0) and (2,0): the
//    vertical edges (-1,-0.3)-(-1,0.3) etc. are Delaunay edges (their
//    diametral circles are empty), and all three cross the segment from
//    (-2,0) to (2,0). Constraining that segment gives cells that each lie on
//    one side of it. Both triangulations cover the convex hull with all
//    eight points on its boundary: 2 * 8 - 8 - 2 = 6 cells.
// 3. Constraining both diagonals of the quadrilateral of 1. throws.
//
// alpha * l_char = 100 is far above every circumradius, so the alpha test
// keeps all triangles.

#include <surfin/remeshing/alpha_shape_mesher.h>

#include <iostream>
#include <vector>

using namespace surfin::remeshing;

namespace
{
  bool
  has_edge(const Mesh &mesh, const unsigned int a, const unsigned int b)
  {
    for (const auto &cell : mesh.cells)
      for (unsigned int k = 0; k < 3; ++k)
        if ((cell[k] == a && cell[(k + 1) % 3] == b) ||
            (cell[k] == b && cell[(k + 1) % 3] == a))
          return true;
    return false;
  }

  void
  print_cells(const Mesh &mesh)
  {
    std::cout << "cells:";
    for (const auto &cell : mesh.cells)
      std::cout << " [" << cell[0] << ' ' << cell[1] << ' ' << cell[2] << ']';
    std::cout << std::endl;
  }

  // Whether no cell has corners strictly on both sides of the line y = 0.
  bool
  cells_on_one_side_of_x_axis(const std::vector<Point2> &X, const Mesh &mesh)
  {
    for (const auto &cell : mesh.cells)
      {
        bool above = false, below = false;
        for (const unsigned int v : cell)
          {
            above = above || X[v][1] > 0;
            below = below || X[v][1] < 0;
          }
        if (above && below)
          return false;
      }
    return true;
  }
} // namespace

int
main()
{
  try
    {
      AlphaShapeParameters parameters;
      parameters.alpha  = 100;
      parameters.l_char = 1;

      std::cout << "thin quadrilateral" << std::endl;
      const std::vector<Point2> quadrilateral = {Point2(-1, 0),
                                                 Point2(1, 0),
                                                 Point2(0, 0.25),
                                                 Point2(0, -0.25)};
      for (const bool constrained : {false, true})
        {
          std::vector<std::array<unsigned int, 2>> constraints;
          if (constrained)
            constraints.push_back({{0, 1}});
          const Mesh mesh = generate_alpha_shape_mesh(quadrilateral,
                                                      constraints,
                                                      parameters,
                                                      {});
          std::cout << (constrained ? "with" : "without")
                    << " constraint 0-1: ";
          print_cells(mesh);
          std::cout << "  edge 0-1 present: "
                    << (has_edge(mesh, 0, 1) ? "yes" : "no")
                    << ", edge 2-3 present: "
                    << (has_edge(mesh, 2, 3) ? "yes" : "no")
                    << ", boundary edges: " << mesh.boundary_edges.size()
                    << std::endl;
        }

      std::cout << "strip" << std::endl;
      const std::vector<Point2> strip = {Point2(-2, 0),
                                         Point2(2, 0),
                                         Point2(-1, 0.3),
                                         Point2(0, 0.3),
                                         Point2(1, 0.3),
                                         Point2(-1, -0.3),
                                         Point2(0, -0.3),
                                         Point2(1, -0.3)};
      for (const bool constrained : {false, true})
        {
          std::vector<std::array<unsigned int, 2>> constraints;
          if (constrained)
            constraints.push_back({{0, 1}});
          const Mesh mesh =
            generate_alpha_shape_mesh(strip, constraints, parameters, {});
          std::cout << (constrained ? "with" : "without")
                    << " constraint 0-1: cells " << mesh.cells.size()
                    << ", edge 0-1 present: "
                    << (has_edge(mesh, 0, 1) ? "yes" : "no")
                    << ", vertical edges present: "
                    << (has_edge(mesh, 2, 5) && has_edge(mesh, 3, 6) &&
                            has_edge(mesh, 4, 7)
                          ? "yes"
                          : "no")
                    << ", cells on one side of 0-1: "
                    << (cells_on_one_side_of_x_axis(strip, mesh) ? "yes" : "no")
                    << std::endl;
        }

      // An L-shaped body: [0,2]^2 without [1,2]x[1,2], points on the unit
      // grid, its boundary loop as constraints, alpha so large that no
      // triangle fails the alpha test. The convex hull has area 3.5 (the
      // reflex corner is cut by the hull edge (2,1)-(1,2)); only the L
      // (area 3) is enclosed by the constraints.
      {
        const std::vector<Point2>                L = {Point2(0, 0),
                                                      Point2(1, 0),
                                                      Point2(2, 0),
                                                      Point2(2, 1),
                                                      Point2(1, 1),
                                                      Point2(1, 2),
                                                      Point2(0, 2),
                                                      Point2(0, 1)};
        std::vector<std::array<unsigned int, 2>> loop;
        for (unsigned int i = 0; i < L.size(); ++i)
          loop.push_back({{i, static_cast<unsigned int>((i + 1) % L.size())}});
        AlphaShapeParameters keep_all;
        keep_all.alpha  = 1e6;
        keep_all.l_char = 1;
        auto area       = [&](const Mesh &mesh) {
          double a = 0;
          for (const auto &c : mesh.cells)
            a += 0.5 * ((L[c[1]][0] - L[c[0]][0]) * (L[c[2]][1] - L[c[0]][1]) -
                        (L[c[2]][0] - L[c[0]][0]) * (L[c[1]][1] - L[c[0]][1]));
          return a;
        };
        const Mesh hull   = generate_alpha_shape_mesh(L, loop, keep_all, {});
        const Mesh inside = generate_alpha_shape_mesh(
          L, loop, keep_all, {}, MeshRegion::inside_constraints);
        std::cout << "L-shape: convex hull area " << area(hull) << " (3.5), "
                  << "inside the constraints " << area(inside) << " (3), "
                  << inside.boundary_edges.size() << " boundary edges (8)"
                  << std::endl;
      }

      std::cout << "crossing constraints" << std::endl;
      try
        {
          generate_alpha_shape_mesh(quadrilateral,
                                    {{{0, 1}}, {{2, 3}}},
                                    parameters,
                                    {});
          std::cout << "not rejected" << std::endl;
        }
      catch (const std::runtime_error &exc)
        {
          std::cout << "rejected: " << exc.what() << std::endl;
        }
      // A boundary that folded onto itself (A -> B -> C -> D, C -> D
      // crossing A -> B at (0.36, 0.36)) loses the crossing edges of the
      // fold, whatever the groups; crossing edges that do not follow each
      // other (the two diagonals) are left out within one group and kept
      // between two.
      {
        const std::vector<Point2>       Z   = {Point2(0, 0),
                                               Point2(1, 1),
                                               Point2(0.2, 0.6),
                                               Point2(0.6, 0)};
        const std::vector<unsigned int> one = {2, 2, 2, 2}, two = {1, 1, 2, 2};
        std::cout
          << "fold A-B-C-D of groups 1122: "
          << without_self_crossings(Z, two, {{{0, 1}}, {{1, 2}}, {{2, 3}}})
               .size()
          << " of 3 edges kept (B-C); crossing diagonals of groups "
             "2222: "
          << without_self_crossings(quadrilateral, one, {{{0, 1}}, {{2, 3}}})
               .size()
          << " of 2 kept, of groups 1122: "
          << without_self_crossings(quadrilateral, two, {{{0, 1}}, {{2, 3}}})
               .size()
          << " of 2 kept" << std::endl;
      }
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
