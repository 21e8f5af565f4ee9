#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <surfin/remeshing/point_cloud.h>

#include <functional>

namespace surfin
{
  namespace remeshing
  {
    /// Which characteristic length the alpha test (2.53) uses.
    enum class CharacteristicLength
    {
      /// One length l_char for all triangles.
      constant,
      /// l_char^loc of (2.55): mean of d_avg over the three corners.
      local
    };

    /// Which triangles of the constrained Delaunay triangulation are
    /// candidates for the alpha test.
    enum class MeshRegion
    {
      /// All triangles of the convex hull.
      convex_hull,
      /// Only triangles enclosed by the constrained edges, which then must
      /// be closed loops (the previous boundary).
      inside_constraints
    };

    struct AlphaShapeParameters
    {
      double               alpha       = 1.2;
      CharacteristicLength length_mode = CharacteristicLength::constant;
      double               l_char      = 1.0;

      /// Declares "alpha", "characteristic length" and "l_char" in the
      /// current subsection, with the values of @p defaults as defaults.
      static void
      declare_parameters(dealii::ParameterHandler   &prm,
                         const AlphaShapeParameters &defaults);
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * Constrained Delaunay triangulation of the points @p X (CGAL) that
     * contains the segments @p constrained_edges (the previous boundary
     * polygon), followed by the alpha test (2.53): a triangle T is rejected
     * where alpha * l_char < r_circum(T); l_char is the constant length or,
     * in local mode, the mean of @p d_avg over the corners of T (d_avg
     * computed on the previous mesh, see average_neighbour_distance()).
     * With MeshRegion::inside_constraints the constrained edges are the
     * boundary of the previous body, its loops oriented with the body on
     * their left (as Mesh::boundary_edges), and only triangles around which
     * they wind at least once are candidates: a body does not grow into the
     * space around it (contact and bonding between bodies will come with
     * their own rules). The result is canonical (see canonicalize()) and has
     * its boundary extracted.
     *
     * A step can move parts of the previous body into each other, typically
     * the two sides of a hole that the alpha test opened and the
     * deformation closes again, and no smaller step avoids it for long.
     * Where that turns a hole's loop round (winding number 2 inside), or
     * makes constrained edges cross (then left out of the CDT, and the
     * winding number taken at each triangle's centroid), the overlap
     * becomes material: the hole closes.
     *
     * @p alpha_scale, if given, scales alpha per triangle (the material
     * separation of section 4.3.3).
     *
     * @p d_avg is only used in local mode, where it needs one entry per
     * point (points new since the previous mesh need a value too: with
     * d_avg = 0 they shrink l_char of their triangles); in constant mode it
     * may be empty. Throws a dealii::ExcMessage if
     * two points coincide (CGAL would keep only one of them) and
     * std::runtime_error if two constrained edges cross with
     * MeshRegion::convex_hull (a constrained edge that runs through a point
     * is split there).
     */
    Mesh
    generate_alpha_shape_mesh(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const AlphaShapeParameters                     &parameters,
      const std::vector<double>                      &d_avg,
      const MeshRegion region = MeshRegion::convex_hull,
      const std::function<double(const std::array<unsigned int, 3> &)>
        &alpha_scale = {});

    /**
     * generate_alpha_shape_mesh() for each body on its own (section 4.3,
     * step 4: the CDT and the alpha shape "are performed separately for
     * both contacting bodies"), so that no cell joins two bodies and bodies
     * in contact, whose boundaries may overlap by the penetration the
     * contact method allows, do not disturb each other's CDT. Body b has the
     * points i with body[i] == b and the constrained edges between two of
     * them; the result is the union of the bodies' meshes (canonical, with
     * its boundary). With a single body it is generate_alpha_shape_mesh()
     * of all points.
     */
    Mesh
    generate_body_meshes(
      const std::vector<Point2>                      &X,
      const std::vector<unsigned int>                &body,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const AlphaShapeParameters                     &parameters,
      const std::vector<double>                      &d_avg,
      const MeshRegion region = MeshRegion::convex_hull,
      const std::function<double(const std::array<unsigned int, 3> &)>
        &alpha_scale = {});

    /**
     * The candidate triangles of generate_alpha_shape_mesh() before the
     * alpha test: the constrained Delaunay triangulation of @p X with the
     * segments @p constrained_edges, restricted to @p region as described
     * there (in CGAL's order, not canonical). For meshers with their own
     * acceptance rule per triangle (the connection zone of two bodies).
     */
    std::vector<std::array<unsigned int, 3>>
    constrained_delaunay_cells(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const MeshRegion region = MeshRegion::convex_hull);

    /**
     * @p constrained_edges (oriented boundary loops) without the pairs that
     * cross each other where the previous boundary crossed itself: within
     * three edges along the boundary (a fold, such as a thin needle of a
     * free surface or the first bond of a falling melt with the plate,
     * whose sides a step moved through each other), or with all four end
     * points in one group of @p point_group (a body's surface run into
     * itself). Those edges separate nothing any more. Crossings of distant
     * parts of two groups (one body run into the other) are kept.
     */
    std::vector<std::array<unsigned int, 2>>
    without_self_crossings(
      const std::vector<Point2>                      &X,
      const std::vector<unsigned int>                &point_group,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges);

    /// Whether the triangle @p cell of the points @p X passes the alpha
    /// test (2.53) with @p parameters (and @p d_avg in local mode), alpha
    /// scaled by @p alpha_scale.
    bool
    passes_alpha_test(const std::vector<Point2>         &X,
                      const std::array<unsigned int, 3> &cell,
                      const AlphaShapeParameters        &parameters,
                      const std::vector<double>         &d_avg,
                      const double                       alpha_scale = 1.0);

    /**
     * Boundary id of an edge from the tags of its end points: 1 + the index
     * of the lowest tag bit both points share, or 0 if they share none.
     */
    dealii::types::boundary_id
    edge_boundary_id(const std::uint8_t tags_a, const std::uint8_t tags_b);

    /**
     * Build a deal.II triangulation of triangles whose vertex i is X[i] and
     * whose cell k is mesh.cells[k]. Boundary faces receive
     * edge_boundary_id() of their end points. Points of no cell remain
     * vertices of no cell (deal.II 9.4 accepts them; note that
     * Triangulation::get_used_vertices() still flags them as used). Any
     * previous content of @p triangulation is cleared first.
     */
    void
    build_triangulation(const std::vector<Point2>       &X,
                        const Mesh                      &mesh,
                        const std::vector<std::uint8_t> &boundary_tags,
                        dealii::Triangulation<2>        &triangulation);
  } // namespace remeshing
} // namespace surfin
