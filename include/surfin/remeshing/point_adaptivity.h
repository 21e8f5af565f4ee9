#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace surfin
{
  namespace remeshing
  {
    /// The parameter @p name of the form "min, max" (numbers, or inf and
    /// -inf for no bound) as the box bounds {min, max}; throws an
    /// InputError for text that is no number and for an empty range.
    std::array<double, 2>
    get_range(dealii::ParameterHandler &prm, const std::string &name);

    /**
     * PFEM point insertion and removal, thesis section 2.4.3 (Algorithm 1,
     * (2.61)-(2.63)) with the extensions of section 4.3.1: the data checks
     * for holes and cracks and the plastic-strain-dependent insertion
     * radius (4.48).
     *
     * Thresholds, all relative to the global seed size l_seed of the initial
     * cloud (for a graded cloud an approximate average of the region that is
     * adapted):
     * - insertion (2.61): a point is inserted for a triangle T with
     *   r_c(T) > r_c^max. With InsertionRadius::constant, r_c^max =
     *   a l_seed / sqrt(3) (the circumradius of an equilateral triangle of
     *   side a l_seed), a = 2. With InsertionRadius::plastic_strain,
     *   r_c^max = alpha_ins(eps_p) l_seed, (4.48): note that (4.48) has no
     *   1/sqrt(3), so the default alpha_ins = 2/sqrt(3) for small strains is
     *   the same threshold as (2.61) with a = 2; a is not used in this mode.
     *   alpha_ins is piecewise linear in the plastic strain (thesis
     *   Fig. 4.16; the figure's numbers are not in the text, the defaults
     *   here: 2/sqrt(3) up to eps_p = 0.2, linear down to 0.5 at eps_p = 1,
     *   constant beyond). As in the thesis, r_c^max is global (no local
     *   length as in (2.55); the remark after (4.48) explains why).
     * - removal (2.62): an edge shorter than l_ed^min = b l_seed is treated,
     *   b = 0.4.
     * - termination (2.63): the edge is only treated if every triangle
     *   adjacent to it (the one or two triangles that share it) has
     *   r_c > r_c^min = c l_seed / sqrt(3), c = 0.7. The text of 2.4.3 gives
     *   c = 0.7; line 1 of Algorithm 1 writes 0.4 l_seed / sqrt(3) instead.
     *   We follow the text; c = 0.4 gives the variant of Algorithm 1.
     *
     * Parameters are declared in the current subsection; the defaults are
     * those of the member initializers.
     */
    struct PointAdaptivityParameters
    {
      /// How the insertion radius r_c^max is chosen.
      enum class InsertionRadius
      {
        /// r_c^max = a l_seed / sqrt(3), (2.61).
        constant,
        /// r_c^max = alpha_ins(eps_p) l_seed, (4.48).
        plastic_strain
      };

      /// Whether adapt_points() does anything.
      bool enable = false;
      /// Global seed size l_seed.
      double          l_seed                = 1.;
      InsertionRadius insertion_radius_mode = InsertionRadius::constant;
      /// Factor a of r_c^max = a l_seed / sqrt(3), (2.61).
      double insertion_factor = 2.;
      /// Factor b of l_ed^min = b l_seed, (2.62).
      double removal_factor = 0.4;
      /// Factor c of r_c^min = c l_seed / sqrt(3), (2.63).
      double termination_factor = 0.7;
      /**
       * A boundary edge is only split (Algorithm 1, lines 8-9) if it is
       * longer than this factor times l_ed^min. 1 is Algorithm 1; footnote 3
       * of section 2.4.3 recommends 2 (e.g. on contact surfaces) so that the
       * two halves are not collapsed again in the next step.
       */
      double boundary_insertion_length_factor = 1.;
      /// Breakpoints eps_p of alpha_ins (strictly increasing).
      std::vector<double> alpha_ins_plastic_strains = {0.2, 1.};
      /// Values alpha_ins > 0 at the breakpoints.
      std::vector<double> alpha_ins_values = {1.1547005383792515, 0.5};
      /**
       * The adaptivity region, an axis-aligned box [x_min, x_max] x
       * [y_min, y_max] (infinite bounds allowed): only points inside it are
       * created, moved or removed. Default: everywhere. The thesis example
       * of section 4.5.2 adapts "y > 3 mm" only, i.e. y_range = {3, inf}.
       */
      std::array<double, 2> x_range = {
        {-std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::infinity()}};
      std::array<double, 2> y_range = {
        {-std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::infinity()}};
      /**
       * The groups (PointCloud::group) that are adapted; empty: all. The
       * thesis example of section 4.5.2 adapts the lower body only.
       */
      std::vector<unsigned int> groups;

      /// Declares the parameters above in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /**
       * Reads them back; throws surfin::InputError naming the parameter for
       * l_seed, a, b, c or the boundary factor <= 0, alpha_ins breakpoints
       * that are missing, of different numbers, not strictly increasing in
       * eps_p or with values <= 0, and a region bound that is not a number
       * or an empty region (min >= max).
       */
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// alpha_ins(eps_p) of (4.48): piecewise linear through the
      /// breakpoints, constant before the first and after the last one.
      double
      alpha_ins(const double plastic_strain) const;

      /// r_c^max for an element with (averaged) plastic strain @p
      /// plastic_strain: (2.61) or (4.48), depending on the mode.
      double
      insertion_radius(const double plastic_strain = 0.) const;

      /// l_ed^min = b l_seed of (2.62).
      double
      removal_length() const;

      /// r_c^min = c l_seed / sqrt(3) of (2.63).
      double
      termination_radius() const;

      /// Whether @p x lies in the adaptivity region (closed box).
      bool
      in_region(const Point2 &x) const;

      /// Whether points of group @p group are adapted.
      bool
      adapts_group(const unsigned int group) const;
    };


    /// How a point of the adapted cloud came about.
    enum class PointOrigin
    {
      /// An old point, unchanged.
      kept,
      /// Inserted in the centroid of a triangle (2.61).
      cell_centre,
      /// Inserted in the middle of a boundary edge (2.61).
      boundary_edge_midpoint,
      /// The midpoint of a collapsed edge (2.62).
      collapse_midpoint
    };


    /**
     * The old points a point of the adapted cloud is interpolated from: its
     * data is sum_k weight[k] * old data[parent[k]], k < n_parents.
     */
    struct PointParents
    {
      PointOrigin                 origin    = PointOrigin::kept;
      unsigned int                n_parents = 0;
      std::array<unsigned int, 3> parent    = {{0, 0, 0}};
      std::array<double, 3>       weight    = {{0., 0., 0.}};
    };


    /// What adapt_points() did, and the map from the old to the new cloud.
    struct PointAdaptivityResult
    {
      unsigned int n_points_before = 0;
      unsigned int n_points_after  = 0;

      /// Points inserted in the centroid of a triangle.
      unsigned int n_inserted_in_cells = 0;
      /// Points inserted in the middle of a boundary edge.
      unsigned int n_inserted_on_boundary = 0;
      /// Edges collapsed to their midpoint (two points out, one in).
      unsigned int n_edges_collapsed = 0;
      /// Interior end points removed from edges with one boundary end.
      unsigned int n_inside_points_removed = 0;

      /// Triangles above r_c^max whose longest boundary edge was too short.
      unsigned int n_insertions_skipped_short_edge = 0;
      /// Triangles above r_c^max with three boundary points but no boundary
      /// edge (between holes or cracks, 4.3.1).
      unsigned int n_insertions_skipped_no_boundary_edge = 0;
      /// Triangles above r_c^max whose corners belong to different groups.
      unsigned int n_insertions_skipped_groups = 0;
      /// Triangles above r_c^max whose boundary edge lies on a periodic side
      /// edge that has no image edge on the other side (or whose image was
      /// split already).
      unsigned int n_insertions_skipped_periodic = 0;

      /// Short edges kept by the termination criterion (2.63).
      unsigned int n_removals_skipped_termination = 0;
      /// Short edges kept because a point to be removed is protected (a
      /// corner, a pinch point or an interior point with tags).
      unsigned int n_removals_skipped_protected = 0;
      /// Short edges between two boundary points that are not a boundary
      /// edge of a simple part of the boundary (holes, cracks, 4.3.1).
      unsigned int n_removals_skipped_hole_check = 0;
      /// Short edges kept because one of their points already took part in
      /// a removal, or the boundary loop would get fewer than three edges.
      unsigned int n_removals_skipped_conflict = 0;
      /// Short edges between points of different groups.
      unsigned int n_removals_skipped_groups = 0;

      /// Old index -> new index (numbers::invalid_unsigned_int if removed),
      /// as PointCloud::compact().
      std::vector<unsigned int> new_index;
      /// For each point of the new cloud the old points it comes from.
      std::vector<PointParents> parents;
      /**
       * The boundary loops of the old mesh in the new numbering, with split
       * edges split and collapsed edges dropped: the constrained edges for
       * the next generate_alpha_shape_mesh(), layout as
       * Mesh::boundary_edges / Mesh::loop_starts.
       */
      std::vector<std::array<unsigned int, 2>> boundary_edges;
      std::vector<unsigned int>                loop_starts;

      unsigned int
      n_inserted() const
      {
        return n_inserted_in_cells + n_inserted_on_boundary;
      }

      /// Points that left the cloud (a collapse counts two out, one in).
      unsigned int
      n_removed() const
      {
        return 2 * n_edges_collapsed + n_inside_points_removed;
      }
    };


    /**
     * Point insertion and removal of Algorithm 1 (with the checks of 4.3.1)
     * on @p cloud, whose placements X are the updated ones and on which
     * @p mesh is the previous (alpha-shaped) triangulation, counter-clockwise
     * with its boundary extracted (as generate_alpha_shape_mesh() returns
     * it). Both steps look at the old mesh and old data only; the cloud is
     * then rebuilt: the kept points in their order, followed by the
     * inserted points (insertions in cell order, then collapse midpoints in
     * the order of the removal loop). The caller remeshes, with
     * result.boundary_edges as constrained edges, and transfers the state
     * variables.
     *
     * A point is a boundary point if it lies on a boundary edge of @p mesh
     * (boundary_tags are not used for this). Points of no cell are kept
     * untouched.
     *
     * Insertion, for each triangle T with r_c(T) > r_c^max (2.61):
     * - if T has a boundary edge (one of its edges is in the boundary edge
     *   list, 4.3.1): a point in the middle of its longest boundary edge,
     *   provided that edge is longer than
     *   boundary_insertion_length_factor * l_ed^min (Algorithm 1, lines 8-11;
     *   the removal criterion has priority);
     * - else if T has at most one boundary point (Algorithm 1, line 5) or
     *   two (4.3.1: a triangle between holes or cracks): a point in the
     *   centroid of T (the "element centre"; the centroid always lies inside
     *   T, unlike the circumcentre);
     * - else (three boundary points, no boundary edge, 4.3.1): skipped.
     * The new point lies in the region and all corners of T in adapted
     * groups of the same group.
     *
     * Removal, for each edge of the mesh with length < l_ed^min (2.62), the
     * shortest first (ties by point indices), if every adjacent triangle has
     * r_c > r_c^min (2.63, Algorithm 1 line 15), both end points lie in the
     * region and in the same adapted group, and neither took part in a
     * removal in this call yet:
     * - two interior points: collapse to the midpoint;
     * - one boundary point: the interior point is removed (2.62), the
     *   boundary point stays as it is;
     * - two boundary points (4.3.1): collapsed to the midpoint only if the
     *   edge is a boundary edge and each end point has exactly one other
     *   boundary edge (else it touches a hole, crack or pinch point and is
     *   skipped), and the boundary loop keeps at least three edges.
     * Protected points are never removed, so an edge that would remove one
     * is skipped: a boundary point is protected unless it has exactly two
     * boundary edges and both carry exactly the tags of the point (the tags
     * of an edge being those its two end points share), i.e. corners
     * between differently tagged sides, points with a tag of their own (a
     * single constrained point) and pinch points are protected; an interior
     * point is protected if it has any tag. Corners are defined by the tags
     * only: a geometric corner of a free (untagged) surface is not
     * protected. Edges that the insertion creates are only looked at in the
     * next call, as in Algorithm 1, where removal loops over the old edge
     * list. Removal changes the boundary only by collapsing a boundary
     * edge, which moves the boundary locally by at most l_ed^min / 2; the
     * function does not check that no interior point ends up outside the
     * new boundary polygon (with inside_constraints remeshing such a point
     * would be left in no cell).
     *
     * Data of the new points (4.3.1, "interpolation of node data"): X, u,
     * velocity, stress_rate, d_avg and phi are interpolated linearly, i.e. averaged over
     * the three corners (centroid) or the two ends (midpoints); for d_avg
     * this is the average the thesis recommends. Since u is interpolated,
     * a point inserted on a Dirichlet edge starts with the interpolated
     * prescribed displacement. boundary_tags: a boundary midpoint gets the
     * tags both ends share, so the Dirichlet conditions of those tags apply
     * to it (Dirichlet recovery, Algorithm 1 lines 24-26; with tags stored
     * per point, renumbering needs no further step); a collapse midpoint
     * gets the (equal) tags of its ends; a centroid gets none.
     * reference_nodal_force (nodal Neumann data, which the thesis does not
     * transfer): 0 at inserted points; a collapse midpoint gets the sum of
     * both ends, and a removed interior point passes its force to the
     * boundary end of its edge, so the resultant is kept. group: that of
     * the parents.
     *
     * @p nodal_plastic_strain: the smoothed equivalent plastic strain per
     * point (e.g. volume_weighted_nodal_average() of the element values, as
     * in 4.3.1); the strain of a triangle is the mean over its corners.
     * Needed (one value per point) with InsertionRadius::plastic_strain,
     * ignored otherwise (may be empty).
     *
     * @p periodic_pairs: points of periodic side edges that are images of
     * each other, {left, right} (see periodic_pairs()). They are never
     * removed, and a boundary edge between two of them is split only
     * together with its image edge on the other side, whose midpoint is
     * inserted with it: the sides stay images of each other.
     *
     * If parameters.enable is false, nothing changes and the result is the
     * identity map.
     *
     * Not covered: the data of contact and boundary refinement of 4.3.1
     * (edge traction history, outward normals, element heights) and the
     * temperature of Algorithm 1, which the point cloud does not hold yet;
     * they can be interpolated with result.parents (see
     * interpolate_to_adapted_points()).
     */
    PointAdaptivityResult
    adapt_points(
      PointCloud                                     &cloud,
      const Mesh                                     &mesh,
      const std::vector<double>                      &nodal_plastic_strain,
      const PointAdaptivityParameters                &parameters,
      const std::vector<std::array<unsigned int, 2>> &periodic_pairs = {});


    /**
     * Values of a nodal field on the adapted cloud from its values on the
     * old one, with the weights of result.parents (linear interpolation;
     * kept points keep their value exactly).
     */
    std::vector<double>
    interpolate_to_adapted_points(const PointAdaptivityResult &result,
                                  const std::vector<double>   &old_values);


    /**
     * Per point the area-weighted average of @p cell_values over the cells
     * of @p mesh that contain it (the "volume weighted average from all
     * adjacent elements" of 4.3.1); 0 for points of no cell.
     */
    std::vector<double>
    volume_weighted_nodal_average(const std::vector<Point2> &X,
                                  const Mesh                &mesh,
                                  const std::vector<double> &cell_values);
  } // namespace remeshing
} // namespace surfin
