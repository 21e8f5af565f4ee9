#pragma once

#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <vector>

namespace surfin
{
  namespace remeshing
  {
    /**
     * The outward vertex normals of the boundary polygon @p boundary_edges
     * (oriented with the body on their left, as Mesh::boundary_edges) at
     * the placements @p X: per point the normalised sum of the outward unit
     * normals of its two edges. Zero for points off the polygon and for
     * pinch points (more than two edges), where a vertex has no single
     * outward direction.
     */
    std::vector<Vector2>
    boundary_vertex_normals(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &boundary_edges);

    /**
     * Algorithm 2 of section 4.3.2 for one triangle @p cell of the points
     * @p X whose corners all lie on the previous boundary (@p normals: its
     * vertex normals, boundary_vertex_normals()); false for any other
     * triangle. The triangle lies outside the previous boundary where, at
     * one of its corners k with outward normal n_k,
     * - Criterion 1 ([27]): the corner lies behind the centroid x_c,
     *   (x_k - x_c) . n_k < 0, or
     * - Criterion 2 (the thesis): n_k points into the triangle, i.e. lies
     *   inside the angle between the edges from x_k to the other two
     *   corners.
     * The thesis' text rejects a triangle "if an outward normal vector
     * points into the element"; the printed line 7 of Algorithm 2 reads
     * "b_k == false", which would reject every triangle at a straight
     * boundary, so the text is followed.
     */
    bool
    lies_outside_previous_boundary(const std::vector<Point2>         &X,
                                   const std::array<unsigned int, 3> &cell,
                                   const std::vector<Vector2>        &normals);

    /**
     * Boundary refinement (section 4.3.2, Algorithm 2): removes from
     * @p mesh (a CDT with its alpha shape, cells on the placements @p X)
     * the cells that lie outside the previous boundary @p previous_boundary
     * by lies_outside_previous_boundary(), and extracts the boundary of
     * what remains. Where the two sides of a body meet (a closing crack, a
     * chip pressed back onto its base), the cells between them would
     * otherwise join them. Returns the number of cells removed.
     */
    unsigned int
    remove_cells_outside_previous_boundary(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &previous_boundary,
      Mesh                                           &mesh);
  } // namespace remeshing
} // namespace surfin
