#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <vector>

namespace surfin
{
  namespace remeshing
  {
    /// Point groups I_gpn of the deposition (5.46), stored in
    /// PointCloud::group.
    constexpr unsigned int plate_group  = 1;
    constexpr unsigned int stream_group = 2;

    /// Element groups I_gpe of (5.46).
    enum class ElementGroup : unsigned int
    {
      plate      = 1,
      stream     = 2,
      connection = 3
    };

    /// I_gpe from the sum of the point groups of the corners, (5.46).
    ElementGroup
    element_group(const std::array<unsigned int, 3> &cell,
                  const std::vector<unsigned int>   &point_group);

    /// How the connection zone between baseplate and stream is meshed,
    /// section 5.2.
    struct ConnectionZoneParameters
    {
      enum class Method
      {
        /// Connection elements take the alpha test with a smaller alpha.
        reduced_alpha,
        /// Connection elements are kept where all their corners lie at
        /// most h_gap above the plate surface (no alpha test).
        threshold,
        /// The threshold at the front of the connection, the standard
        /// alpha test behind it.
        progression
      };
      Method method = Method::progression;
      /// alpha of the connection elements (reduced-alpha method).
      double reduced_alpha = 0.7;
      /// h_gap of the threshold and progression methods (the thesis uses
      /// l_seed of the stream).
      double gap_height = 0.0125;
      /// The height y of the baseplate's top surface, from which h_gap is
      /// measured.
      double surface_height = 0.0;
      /// The x of the stream's centre line (the symmetry line), from which
      /// the progression front is measured.
      double centre_line = 0.0;

      /// Declares "method", "reduced alpha", "gap height", "surface
      /// height" and "centre line" in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * One common mesh of the baseplate and stream points (section 5.2):
     * the constrained Delaunay triangulation of all points (with the
     * previous boundary @p constrained_edges, region as in
     * generate_alpha_shape_mesh()), whose plate and stream elements take
     * the alpha test (2.53) with @p alpha_shape, and whose connection
     * elements (corners of both groups, (5.46)) are kept by the rule of
     * @p connection:
     * - reduced alpha: the alpha test with alpha = reduced_alpha;
     * - threshold: all corners at most gap_height above surface_height;
     * - progression: the threshold elements, which set the front d_max =
     *   the largest distance of one of their corners from the centre line,
     *   and every connection element behind the front (all corners within
     *   d_max of the centre line) that passes the standard alpha test.
     * Where the previous boundary crossed itself in a fold or within one
     * group, the crossing edges are left out (without_self_crossings());
     * other crossings throw std::runtime_error.
     * The result is canonical, with its boundary extracted.
     */
    Mesh
    generate_connected_mesh(
      const std::vector<Point2>                      &X,
      const std::vector<unsigned int>                &point_group,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const AlphaShapeParameters                     &alpha_shape,
      const ConnectionZoneParameters                 &connection,
      const std::vector<double>                      &d_avg,
      const MeshRegion region = MeshRegion::convex_hull);
  } // namespace remeshing
} // namespace surfin
