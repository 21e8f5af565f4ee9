// Nodal data, Dirichlet tags and prescribed displacements carried to the
// points that Algorithm 1 inserts on boundary edges (lines 10-12, 24-26)
// and to the midpoints of collapsed boundary edges (lines 19-22), the
// protection of corners, and the removal of an interior point next to the
// boundary (2.62).
//
// Tags: bottom bit 0 (1), right bit 1 (2), top bit 2 (4), left bit 3 (8);
// the corners carry two. Prescribed data: u = (0.3 x, -0.1) on the top
// (a Dirichlet value that varies along the edge), u = 0 elsewhere.
//
// A. Points (0,0), (1,0), (2,0), (2,1), (0,1) and the cells (0,1,4),
//    (1,3,4), (1,2,3), l_seed = 0.8: r_c^max = 2 * 0.8 / sqrt(3) = 0.924.
//    The corner triangles have r_c = sqrt(2)/2 = 0.707, the middle one
//    (right angle at (1,0)) r_c = 1, so only it gets a point, in the middle
//    of its boundary edge (2,1) -> (0,1): at (1,1), with the tags both ends
//    share, 12 & 6 = 4 (top), u = ((0 + 0.6)/2, -0.1) = (0.3, -0.1), the
//    mean velocity, d_avg and phi, and no nodal force. The top edge is
//    split in the boundary loop.
// B. Rectangle [0,3]x[0,1], bottom points at x = 0, 1, 2, 3, top points at
//    x = 0, 1, 1.1, 2, 2.9, 3 and the interior point (1.95, 0.1), Delaunay
//    mesh, l_seed = 1: l_ed^min = 0.4, r_c^min = 0.404. Short edges:
//    - (1,1)-(1.1,1) on the top: collapsed to (1.05,1), tags 4, u the mean
//      (0.315, -0.1), nodal force the sum of both ends;
//    - (2.9,1)-(3,1): (3,1) is a corner (top edge tag 4, right edge tag 2),
//      so it is kept;
//    - (1.95,0.1)-(2,0): one boundary point, the interior point is removed
//      and its nodal force goes to (2,0).
//    The adjacent triangles of these edges are thin (r_c > 0.5), so (2.63)
//    does not stop them.

#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/point_adaptivity.h>

#include <iostream>
#include <string>
#include <vector>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
  Vector2
  vector(const double x, const double y)
  {
    Vector2 v;
    v[0] = x;
    v[1] = y;
    return v;
  }

  std::string
  origin_name(const PointOrigin origin)
  {
    switch (origin)
      {
        case PointOrigin::kept:
          return "kept";
        case PointOrigin::cell_centre:
          return "cell centre";
        case PointOrigin::boundary_edge_midpoint:
          return "boundary edge midpoint";
        case PointOrigin::collapse_midpoint:
          return "collapse midpoint";
      }
    return "";
  }

  // Tags and the prescribed data of the scene, and distinct values of the
  // other fields so that their interpolation shows.
  void
  add(PointCloud &cloud, const double x, const double y, const double width)
  {
    std::uint8_t tags = 0;
    if (y == 0)
      tags |= 1;
    if (x == width)
      tags |= 2;
    if (y == 1)
      tags |= 4;
    if (x == 0)
      tags |= 8;
    const unsigned int i = cloud.add_point(Point2(x, y), tags);
    cloud.u[i]           = y == 1 ? vector(0.3 * x, -0.1) : vector(0, 0);
    cloud.velocity[i]    = vector(x, 2 * y);
    cloud.d_avg[i]       = 1 + 0.1 * i;
    cloud.phi[i]         = 1 + 0.01 * i;
    cloud.reference_nodal_force[i] = y == 1 ? vector(0, -1) : vector(0, 0);
  }

  void
  print(const PointCloud &cloud, const PointAdaptivityResult &result)
  {
    std::cout << "inserted " << result.n_inserted_in_cells << " in cells, "
              << result.n_inserted_on_boundary << " on the boundary; collapsed "
              << result.n_edges_collapsed << ", inside points removed "
              << result.n_inside_points_removed << "; skipped: (2.63) "
              << result.n_removals_skipped_termination << ", protected "
              << result.n_removals_skipped_protected << ", hole check "
              << result.n_removals_skipped_hole_check << "; points "
              << result.n_points_before << " -> " << result.n_points_after
              << std::endl
              << "old -> new:";
    for (const unsigned int i : result.new_index)
      if (i == dealii::numbers::invalid_unsigned_int)
        std::cout << " removed";
      else
        std::cout << ' ' << i;
    std::cout << std::endl;
    for (unsigned int i = 0; i < cloud.size(); ++i)
      {
        const PointParents &p = result.parents[i];
        std::cout << "  point " << i << " (" << origin_name(p.origin) << " of";
        for (unsigned int k = 0; k < p.n_parents; ++k)
          std::cout << ' ' << p.parent[k];
        std::cout << "): X " << cloud.X[i] << ", u " << cloud.u[i]
                  << ", velocity " << cloud.velocity[i] << ", d_avg "
                  << cloud.d_avg[i] << ", phi " << cloud.phi[i] << ", force "
                  << cloud.reference_nodal_force[i] << ", tags "
                  << static_cast<unsigned int>(cloud.boundary_tags[i])
                  << std::endl;
      }
    std::cout << "boundary:";
    remeshing_tests::print_boundary(result.boundary_edges, result.loop_starts);
  }
} // namespace

int
main()
{
  try
    {
      std::cout << "A. insertion on the top edge" << std::endl;
      {
        PointCloud cloud;
        add(cloud, 0, 0, 2);
        add(cloud, 1, 0, 2);
        add(cloud, 2, 0, 2);
        add(cloud, 2, 1, 2);
        add(cloud, 0, 1, 2);
        Mesh mesh;
        mesh.cells = {{{0, 1, 4}}, {{1, 3, 4}}, {{1, 2, 3}}};
        canonicalize(mesh, cloud.X);
        extract_boundary(mesh);

        PointAdaptivityParameters parameters;
        parameters.enable = true;
        parameters.l_seed = 0.8;
        const PointAdaptivityResult result =
          adapt_points(cloud, mesh, {}, parameters);
        print(cloud, result);
      }

      std::cout << "B. removal next to a corner and on the top edge"
                << std::endl;
      {
        PointCloud cloud;
        for (const double x : {0., 1., 2., 3.})
          add(cloud, x, 0, 3);
        for (const double x : {0., 1., 1.1, 2., 2.9, 3.})
          add(cloud, x, 1, 3);
        add(cloud, 1.95, 0.1, 3);
        cloud.reference_nodal_force.back() = vector(0.5, -0.5);

        AlphaShapeParameters alpha;
        alpha.alpha     = 10;
        alpha.l_char    = 1;
        const Mesh mesh = generate_alpha_shape_mesh(cloud.X, {}, alpha, {});
        std::cout << "cells:";
        for (const auto &cell : mesh.cells)
          std::cout << " [" << cell[0] << ' ' << cell[1] << ' ' << cell[2]
                    << "] r_c "
                    << circumradius(cloud.X[cell[0]],
                                    cloud.X[cell[1]],
                                    cloud.X[cell[2]]);
        std::cout << std::endl;

        PointAdaptivityParameters parameters;
        parameters.enable = true;
        parameters.l_seed = 1;
        const PointAdaptivityResult result =
          adapt_points(cloud, mesh, {}, parameters);
        print(cloud, result);

        // The resultant of the nodal forces stays.
        Vector2 total;
        for (const auto &f : cloud.reference_nodal_force)
          total += f;
        std::cout << "sum of the nodal forces " << total << std::endl;
      }
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
