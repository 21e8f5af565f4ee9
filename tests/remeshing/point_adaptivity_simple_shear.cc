// Point insertion and removal (Algorithm 1, (2.61)-(2.63)) in a simple
// shear with large strain.
//
// The cloud is the regular 10 x 10 grid of the unit square (h = l_seed =
// 0.1, 121 points), tagged bottom bit 0, right bit 1, top bit 2, left bit 3
// (corners carry two tags). Its Delaunay mesh (200 right triangles, r_c =
// h / sqrt(2)) moves with the points through the simple shear
// x += gamma y, gamma = 2.5, u = (gamma y, 0): the triangles become long and
// thin (the grid squares are cocircular, so their diagonals are CGAL's
// choice; with its choice here every triangle gets r_c = 2.43 h > r_c^max =
// 2 h / sqrt(3) = 1.155 h), which is the situation of (2.61): the previous,
// already alpha-shaped mesh on the updated placements X_n. So the first
// pass inserts a point in (or on the boundary edge of) every triangle.
// The Delaunay mesh of the sheared grid itself is fine, though (the
// sheared grid is the grid of (h, 0), (h/2, h)), and every new centroid
// lies 0.373 h < l_ed^min from a grid point, so the second pass removes
// many of them again; the third changes nothing.
//
// The adaptivity then alternates with a remesh (constrained Delaunay inside
// the adapted previous boundary, alpha test switched off by a large alpha)
// until a pass changes nothing (at most 10 passes). Checked afterwards:
// - every triangle has r_c <= r_c^max, or it is a boundary triangle whose
//   longest boundary edge is too short to be split (Algorithm 1 line 9);
// - every edge shorter than l_ed^min = 0.4 h is kept by (2.63) (an adjacent
//   triangle with r_c <= r_c^min = 0.7 h / sqrt(3)) or ends in a protected
//   point (a corner between two tags);
// - the area stays 1 (shear keeps volume; points inserted on, or collapsed
//   along, the straight sides stay on them, and the corners are protected);
// - u is linear in the data, u = (gamma y, 0), so the interpolation keeps
//   it exactly at new points; points on a tagged side carry its tag and
//   lie on it (Dirichlet data carried over).

#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/point_adaptivity.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <set>
#include <vector>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
  const double       h     = 0.1;
  const unsigned int n     = 10;
  const double       shear = 2.5;

  Vector2
  horizontal(const double x)
  {
    Vector2 v;
    v[0] = x;
    return v;
  }

  double
  cell_radius(const std::vector<Point2>         &X,
              const std::array<unsigned int, 3> &c)
  {
    return circumradius(X[c[0]], X[c[1]], X[c[2]]);
  }
} // namespace

int
main()
{
  try
    {
      PointCloud cloud;
      for (unsigned int j = 0; j <= n; ++j)
        for (unsigned int i = 0; i <= n; ++i)
          {
            std::uint8_t tags = 0;
            if (j == 0)
              tags |= 1;
            if (i == n)
              tags |= 2;
            if (j == n)
              tags |= 4;
            if (i == 0)
              tags |= 8;
            cloud.add_point(Point2(i * h, j * h), tags);
          }

      AlphaShapeParameters alpha;
      alpha.alpha  = 1.2;
      alpha.l_char = h;
      Mesh mesh    = generate_alpha_shape_mesh(cloud.X, {}, alpha, {});
      cloud.d_avg  = average_neighbour_distance(cloud.X, mesh);

      // The shear moves the points with their mesh.
      double max_ratio = 0;
      for (unsigned int i = 0; i < cloud.size(); ++i)
        {
          const double y    = cloud.X[i][1];
          cloud.u[i]        = horizontal(shear * y);
          cloud.velocity[i] = horizontal(shear * y);
          cloud.X[i][0] += shear * y;
        }

      PointAdaptivityParameters parameters;
      parameters.enable  = true;
      parameters.l_seed  = h;
      const double r_max = parameters.insertion_radius();
      const double l_min = parameters.removal_length();
      const double r_min = parameters.termination_radius();
      for (const auto &cell : mesh.cells)
        max_ratio = std::max(max_ratio, cell_radius(cloud.X, cell) / r_max);
      std::cout << std::setprecision(6) << "r_c^max " << r_max << ", l_ed^min "
                << l_min << ", r_c^min " << r_min << std::endl
                << "sheared: points " << cloud.size() << ", cells "
                << mesh.cells.size() << ", max r_c / r_c^max " << max_ratio
                << std::endl;

      // Remeshing inside the adapted boundary; the alpha test keeps all.
      alpha.alpha = 100.;

      unsigned int pass = 0;
      for (; pass < 10; ++pass)
        {
          const PointAdaptivityResult result =
            adapt_points(cloud, mesh, {}, parameters);
          std::cout << "pass " << pass << ": inserted "
                    << result.n_inserted_in_cells << " in cells, "
                    << result.n_inserted_on_boundary
                    << " on the boundary; collapsed "
                    << result.n_edges_collapsed << ", inside points removed "
                    << result.n_inside_points_removed
                    << "; skipped: short edge "
                    << result.n_insertions_skipped_short_edge
                    << ", no boundary edge "
                    << result.n_insertions_skipped_no_boundary_edge
                    << ", (2.63) " << result.n_removals_skipped_termination
                    << ", protected " << result.n_removals_skipped_protected
                    << ", hole check " << result.n_removals_skipped_hole_check
                    << ", conflict " << result.n_removals_skipped_conflict
                    << "; points " << result.n_points_before << " -> "
                    << result.n_points_after << std::endl;
          if (result.n_inserted() == 0 && result.n_removed() == 0)
            break;
          mesh = generate_alpha_shape_mesh(cloud.X,
                                           result.boundary_edges,
                                           alpha,
                                           cloud.d_avg,
                                           MeshRegion::inside_constraints);

          // The mesh's boundary is the adapted boundary.
          std::set<std::array<unsigned int, 2>> expected(
            result.boundary_edges.begin(), result.boundary_edges.end()),
            actual(mesh.boundary_edges.begin(), mesh.boundary_edges.end());
          if (expected != actual)
            std::cout << "  the remeshed boundary differs from the adapted one"
                      << std::endl;
        }
      std::cout << (pass < 10 ? "converged" : "not converged") << " after "
                << pass << " passes: points " << cloud.size() << ", cells "
                << mesh.cells.size() << ", area "
                << remeshing_tests::mesh_area(cloud.X, mesh) << std::endl;

      // Triangles above r_c^max: only boundary triangles whose longest
      // boundary edge is too short to be split.
      std::set<std::array<unsigned int, 2>> boundary(
        mesh.boundary_edges.begin(), mesh.boundary_edges.end());
      max_ratio                      = 0;
      unsigned int n_large           = 0;
      unsigned int n_large_explained = 0;
      for (const auto &cell : mesh.cells)
        {
          const double r = cell_radius(cloud.X, cell);
          max_ratio      = std::max(max_ratio, r / r_max);
          if (r > r_max)
            {
              ++n_large;
              double longest = 0;
              for (unsigned int k = 0; k < 3; ++k)
                if (boundary.count({{cell[k], cell[(k + 1) % 3]}}))
                  longest = std::max(longest,
                                     cloud.X[cell[k]].distance(
                                       cloud.X[cell[(k + 1) % 3]]));
              if (longest > 0 && longest <= l_min)
                ++n_large_explained;
            }
        }
      std::cout << "max r_c / r_c^max " << max_ratio << ", cells above r_c^max "
                << n_large << " (with a boundary edge too short to split "
                << n_large_explained << ")" << std::endl;

      // Edges below l_ed^min and why they stay.
      std::vector<std::array<unsigned int, 3>> edges; // a, b, cell
      for (unsigned int c = 0; c < mesh.cells.size(); ++c)
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int a = mesh.cells[c][k],
                               b = mesh.cells[c][(k + 1) % 3];
            edges.push_back({{std::min(a, b), std::max(a, b), c}});
          }
      std::sort(edges.begin(), edges.end());
      double       min_length = 1e300;
      unsigned int n_short = 0, n_short_terminated = 0, n_short_corner = 0;
      for (std::size_t e = 0; e < edges.size();)
        {
          std::size_t f               = e;
          bool        small_neighbour = false;
          for (; f < edges.size() && edges[f][0] == edges[e][0] &&
                 edges[f][1] == edges[e][1];
               ++f)
            if (cell_radius(cloud.X, mesh.cells[edges[f][2]]) <= r_min)
              small_neighbour = true;
          const unsigned int a = edges[e][0], b = edges[e][1];
          const double       length = cloud.X[a].distance(cloud.X[b]);
          min_length                = std::min(min_length, length);
          if (length < l_min)
            {
              ++n_short;
              const auto is_corner = [&](const unsigned int p) {
                const std::uint8_t t = cloud.boundary_tags[p];
                return t != 0 && (t & (t - 1)) != 0;
              };
              if (small_neighbour)
                ++n_short_terminated;
              else if (is_corner(a) || is_corner(b))
                ++n_short_corner;
            }
          e = f;
        }
      std::cout << "min edge / l_ed^min " << min_length / l_min
                << ", edges below l_ed^min " << n_short << " (kept by (2.63) "
                << n_short_terminated << ", at a corner " << n_short_corner
                << ")" << std::endl;

      // Dirichlet data: u = (gamma y, 0) everywhere, tags on their sides.
      double       u_error     = 0;
      unsigned int tag_error   = 0;
      unsigned int n_tagged[4] = {0, 0, 0, 0};
      for (unsigned int i = 0; i < cloud.size(); ++i)
        {
          const double x = cloud.X[i][0], y = cloud.X[i][1];
          u_error = std::max(u_error, std::abs(cloud.u[i][0] - shear * y));
          u_error = std::max(u_error, std::abs(cloud.u[i][1]));
          const bool on_side[4] = {std::abs(y) < 1e-12,
                                   std::abs(x - shear * y - 1) < 1e-12,
                                   std::abs(y - 1) < 1e-12,
                                   std::abs(x - shear * y) < 1e-12};
          for (unsigned int k = 0; k < 4; ++k)
            {
              const bool tagged = cloud.boundary_tags[i] & (1u << k);
              n_tagged[k] += tagged;
              if (tagged != on_side[k])
                ++tag_error;
            }
        }
      std::cout << "max |u - (gamma y, 0)| < 1e-12: "
                << (u_error < 1e-12 ? "yes" : "no")
                << ", points tagged bottom/right/top/left " << n_tagged[0]
                << ' ' << n_tagged[1] << ' ' << n_tagged[2] << ' '
                << n_tagged[3] << ", tags off their side " << tag_error
                << std::endl;
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
