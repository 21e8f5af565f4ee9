// Boundary refinement (section 4.3.2, Algorithm 2): cells of the new CDT
// whose corners all lie on the previous boundary and that lie outside it
// (Criterion 1: a corner behind the centroid along its outward normal;
// Criterion 2: an outward normal pointing into the cell) are removed.
// (1) The two criteria on single triangles at a straight boundary: inside,
//     outside, and the corner case of a convex corner.
// (2) A strip with a concave top y = -0.5 + 0.6 x^2, |x| <= 1 (figure
//     4.17): the CDT of its points over the convex hull, all triangles
//     kept by the alpha test, has the triangles between the top and its
//     chord; refined, exactly the cells of the CDT restricted to the
//     inside of the previous boundary remain.
// (3) The body's own CDT inside its boundary loses nothing.
// (4) The two blocks of remeshing/self_contact_meshing, one body (figure
//     4.19b). 1 % of an element apart, the CDT over the convex hull joins
//     them across the gap and the refinement removes every joining cell;
//     the CDT inside the previous boundary has none to begin with. Pressed
//     2 % of an element into each other, the slivers of the overlap lie
//     inside both previous boundaries, and neither criterion sees them
//     (what the self-contact shift of 4.3.5 is for).
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/boundary_refinement.h>

#include "remeshing_test_tools.h"

#include <iostream>

using namespace surfin::remeshing;

namespace
{
  /// The strip [-1, 1] x [-1, y_top(x)] on n x m cells.
  Mesh
  concave_strip(std::vector<Point2> &X, const unsigned int n, const unsigned m)
  {
    for (unsigned int j = 0; j <= m; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        {
          const double x   = -1.0 + 2.0 * i / n;
          const double top = -0.5 + 0.6 * x * x;
          X.emplace_back(x, -1.0 + (top + 1.0) * j / m);
        }
    Mesh mesh;
    for (unsigned int j = 0; j < m; ++j)
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int a = j * (n + 1) + i, b = a + 1, c = a + n + 1,
                             d = c + 1;
          mesh.cells.push_back({{a, b, d}});
          mesh.cells.push_back({{a, d, c}});
        }
    canonicalize(mesh, X);
    extract_boundary(mesh);
    return mesh;
  }
} // namespace

int
main()
{
  // (1) A strip [0, 2] x [-1, 0] with corners on its top (normal +y) and
  // on its bottom (normal -y), and a point above it on the bottom of
  // another part (normal -y).
  {
    const std::vector<Point2> X = {
      Point2(0, 0), Point2(1, 0), Point2(2, 0), Point2(1, -1), Point2(1, 1)};
    // The top of the strip, the body on the left: 2 -> 1 -> 0.
    const std::vector<std::array<unsigned int, 2>> top = {{{2, 1}}, {{1, 0}}};
    std::vector<Vector2> normals = boundary_vertex_normals(X, top);
    std::cout << "normal at the middle of the top: " << normals[1]
              << ", at its ends (one edge each): " << normals[0] << " | "
              << normals[2] << std::endl;
    normals[0] = normals[2] = normals[1];
    normals[3] = normals[4] = -normals[1];
    std::cout << "top, top and bottom corner of the strip: outside = "
              << lies_outside_previous_boundary(X, {{0, 3, 2}}, normals)
              << std::endl;
    std::cout << "the top corners and the point above: outside = "
              << lies_outside_previous_boundary(X, {{0, 2, 4}}, normals)
              << std::endl;
    std::vector<Vector2> partial = normals;
    partial[4]                   = Vector2();
    std::cout << "the same, the point above not on the previous boundary: "
                 "outside = "
              << lies_outside_previous_boundary(X, {{0, 2, 4}}, partial)
              << std::endl;
    // A convex corner: the top-right corner (1, 1) of the square [0, 1]^2
    // with its diagonal normal, its two neighbours on the top and the
    // right side.
    const std::vector<Point2>  Y              = {Point2(1, 1),
                                                 Point2(0.8, 1),
                                                 Point2(1, 0.8)};
    const std::vector<Vector2> corner_normals = {Vector2({std::sqrt(0.5),
                                                          std::sqrt(0.5)}),
                                                 Vector2({0.0, 1.0}),
                                                 Vector2({1.0, 0.0})};
    std::cout << "the cell at a convex corner: outside = "
              << lies_outside_previous_boundary(Y, {{0, 1, 2}}, corner_normals)
              << std::endl;
  }

  AlphaShapeParameters keep_all;
  keep_all.alpha  = 1e6;
  keep_all.l_char = 1;

  // (2) and (3).
  {
    std::vector<Point2> X;
    const Mesh          previous = concave_strip(X, 10, 4);
    Mesh                hull     = generate_alpha_shape_mesh(
      X, previous.boundary_edges, keep_all, {}, MeshRegion::convex_hull);
    const Mesh inside = generate_alpha_shape_mesh(
      X, previous.boundary_edges, keep_all, {}, MeshRegion::inside_constraints);
    std::cout << "concave strip: " << inside.cells.size()
              << " cells inside the previous boundary, " << hull.cells.size()
              << " in the convex hull" << std::endl;
    const unsigned int removed =
      remove_cells_outside_previous_boundary(X, previous.boundary_edges, hull);
    std::cout << "refined: " << removed << " removed, the cells inside remain: "
              << (hull.cells == inside.cells ? "yes" : "no")
              << ", the boundary is the previous one: "
              << (hull.boundary_edges == inside.boundary_edges ? "yes" : "no")
              << std::endl;
    Mesh own = inside;
    std::cout << "the CDT inside the previous boundary, refined: "
              << remove_cells_outside_previous_boundary(X,
                                                        previous.boundary_edges,
                                                        own)
              << " removed" << std::endl;
  }

  // (4)
  {
    std::vector<Point2>       X;
    std::vector<unsigned int> body;
    Mesh                      mesh;
    const unsigned int        first_upper =
      remeshing_tests::two_blocks_of_one_body(X, body, mesh);
    AlphaShapeParameters alpha;
    alpha.alpha       = 1.2;
    alpha.l_char      = 0.1;
    const auto report = [&](const std::string &name, const MeshRegion region) {
      Mesh m =
        generate_alpha_shape_mesh(X, mesh.boundary_edges, alpha, {}, region);
      std::cout << name << ": " << m.cells.size() << " cells, "
                << remeshing_tests::n_cells_joining(m, first_upper)
                << " join the blocks; refined: "
                << remove_cells_outside_previous_boundary(X,
                                                          mesh.boundary_edges,
                                                          m)
                << " removed, "
                << remeshing_tests::n_cells_joining(m, first_upper)
                << " join them" << std::endl;
    };
    report("1 % of an element apart, convex hull", MeshRegion::convex_hull);
    report("1 % of an element apart, inside the previous boundary",
           MeshRegion::inside_constraints);
    for (unsigned int p = first_upper; p < X.size(); ++p)
      X[p][1] -= 0.003;
    report("2 % into each other, inside the previous boundary",
           MeshRegion::inside_constraints);
  }
}
