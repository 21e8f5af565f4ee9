#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <surfin/base/input_error.h>
#include <surfin/remeshing/alpha_shape_mesher.h>

#include <set>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace surfin
{
  namespace remeshing
  {
    namespace
    {
      using Kernel     = CGAL::Exact_predicates_inexact_constructions_kernel;
      using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<
        unsigned int /* point index */,
        Kernel>;
      // Each face stores the winding number of the constraints around it
      // (see below); unvisited faces hold no_winding.
      constexpr int no_winding = std::numeric_limits<int>::min();
      using FaceBase           = CGAL::Triangulation_face_base_with_info_2<
        int,
        Kernel,
        CGAL::Constrained_triangulation_face_base_2<Kernel>>;
      using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
      // Constraints may meet in vertices (and a constraint running through a
      // point is split there), but crossing constraints throw instead of
      // creating new points: a new point would have no data and no index.
      using CDT = CGAL::Constrained_Delaunay_triangulation_2<
        Kernel,
        Tds,
        CGAL::No_constraint_intersection_requiring_constructions_tag>;

      CGAL::Orientation
      orientation(const Point2 &a, const Point2 &b, const Point2 &c)
      {
        return CGAL::orientation(Kernel::Point_2(a[0], a[1]),
                                 Kernel::Point_2(b[0], b[1]),
                                 Kernel::Point_2(c[0], c[1]));
      }

      /**
       * Calls @p f(i, j) for each pair of segments whose interiors cross in
       * a single point that is no end point (what the CDT would need a new
       * vertex for), by the exact orientation predicate. Quadratic, with a
       * bounding-box test first: only called when the CDT found a crossing.
       */
      template <typename Function>
      void
      for_each_crossing(const std::vector<Point2>                      &X,
                        const std::vector<std::array<unsigned int, 2>> &edges,
                        const Function                                 &f)
      {
        for (std::size_t i = 0; i < edges.size(); ++i)
          for (std::size_t j = i + 1; j < edges.size(); ++j)
            {
              const Point2 &a = X[edges[i][0]], &b = X[edges[i][1]];
              const Point2 &c = X[edges[j][0]], &d = X[edges[j][1]];
              bool          apart = false;
              for (unsigned int k = 0; k < 2; ++k)
                apart = apart || std::max(a[k], b[k]) < std::min(c[k], d[k]) ||
                        std::max(c[k], d[k]) < std::min(a[k], b[k]);
              if (apart)
                continue;
              const auto abc = orientation(a, b, c), abd = orientation(a, b, d);
              const auto cda = orientation(c, d, a), cdb = orientation(c, d, b);
              if (abc != CGAL::COLLINEAR && abd != CGAL::COLLINEAR &&
                  abc != abd && cda != CGAL::COLLINEAR &&
                  cdb != CGAL::COLLINEAR && cda != cdb)
                f(i, j);
            }
      }

      /// For each segment whether it crosses another one.
      std::vector<bool>
      crossing_segments(const std::vector<Point2>                      &X,
                        const std::vector<std::array<unsigned int, 2>> &edges)
      {
        std::vector<bool> crossing(edges.size(), false);
        for_each_crossing(X,
                          edges,
                          [&](const std::size_t i, const std::size_t j) {
                            crossing[i] = crossing[j] = true;
                          });
        return crossing;
      }

      /// Winding number of the oriented segments @p edges around @p x
      /// (counter-clockwise turns count positive).
      int
      winding_number(const std::vector<Point2>                      &X,
                     const std::vector<std::array<unsigned int, 2>> &edges,
                     const Point2                                   &x)
      {
        int winding = 0;
        for (const auto &edge : edges)
          {
            const Point2 &a = X[edge[0]], &b = X[edge[1]];
            if (a[1] <= x[1] && b[1] > x[1] &&
                orientation(a, b, x) == CGAL::LEFT_TURN)
              ++winding;
            else if (b[1] <= x[1] && a[1] > x[1] &&
                     orientation(a, b, x) == CGAL::RIGHT_TURN)
              --winding;
          }
        return winding;
      }
    } // namespace


    std::vector<std::array<unsigned int, 2>>
    without_self_crossings(
      const std::vector<Point2>                      &X,
      const std::vector<unsigned int>                &point_group,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges)
    {
      // The edges that leave each point, to walk along the boundary.
      std::unordered_map<unsigned int, std::vector<std::size_t>> leaving;
      for (std::size_t e = 0; e < constrained_edges.size(); ++e)
        leaving[constrained_edges[e][0]].push_back(e);
      // Whether edge @p to follows edge @p from within three edges.
      const auto follows = [&](const std::size_t from, const std::size_t to) {
        std::vector<std::size_t> front = {from};
        for (unsigned int step = 0; step < 3; ++step)
          {
            std::vector<std::size_t> next;
            for (const std::size_t e : front)
              {
                const auto found = leaving.find(constrained_edges[e][1]);
                if (found == leaving.end())
                  continue;
                for (const std::size_t f : found->second)
                  {
                    if (f == to)
                      return true;
                    next.push_back(f);
                  }
              }
            front = std::move(next);
          }
        return false;
      };
      // Whether all end points of edges @p i and @p j lie in one group.
      const auto one_group = [&](const std::size_t i, const std::size_t j) {
        const unsigned int group = point_group[constrained_edges[i][0]];
        for (const std::size_t e : {i, j})
          for (const unsigned int p : constrained_edges[e])
            if (point_group[p] != group)
              return false;
        return true;
      };
      std::vector<bool> left_out(constrained_edges.size(), false);
      for_each_crossing(X,
                        constrained_edges,
                        [&](const std::size_t i, const std::size_t j) {
                          if (one_group(i, j) || follows(i, j) || follows(j, i))
                            left_out[i] = left_out[j] = true;
                        });
      std::vector<std::array<unsigned int, 2>> kept;
      for (std::size_t e = 0; e < constrained_edges.size(); ++e)
        if (!left_out[e])
          kept.push_back(constrained_edges[e]);
      return kept;
    }


    void
    AlphaShapeParameters::declare_parameters(
      dealii::ParameterHandler   &prm,
      const AlphaShapeParameters &defaults)
    {
      prm.declare_entry(
        "alpha",
        dealii::Patterns::Tools::to_string(defaults.alpha),
        dealii::Patterns::Double(0),
        "Factor alpha > 0 of the alpha test (2.53): a triangle is removed "
        "when alpha * l_char is smaller than its circumradius.");
      prm.declare_entry(
        "characteristic length",
        defaults.length_mode == CharacteristicLength::constant ? "constant"
                                                               : "local",
        dealii::Patterns::Selection("constant|local"),
        "Characteristic length l_char of the alpha test: 'constant' uses the "
        "parameter l_char for all triangles, 'local' the mean over the three "
        "corners of the average distance of a point to its neighbours in the "
        "previous mesh, (2.54)-(2.55).");
      prm.declare_entry("l_char",
                        dealii::Patterns::Tools::to_string(defaults.l_char),
                        dealii::Patterns::Double(0),
                        "Constant characteristic length l_char > 0, e.g. the "
                        "smallest point distance of the cloud. Only used "
                        "with 'characteristic length = constant'.");
    }


    void
    AlphaShapeParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_parameters(prm, AlphaShapeParameters());
    }


    void
    AlphaShapeParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      alpha       = get_positive_double(prm, "alpha");
      length_mode = prm.get("characteristic length") == "local"
                      ? CharacteristicLength::local
                      : CharacteristicLength::constant;
      if (length_mode == CharacteristicLength::constant)
        l_char = get_positive_double(prm, "l_char");
      else
        l_char = prm.get_double("l_char");
    }


    bool
    passes_alpha_test(const std::vector<Point2>         &X,
                      const std::array<unsigned int, 3> &cell,
                      const AlphaShapeParameters        &parameters,
                      const std::vector<double>         &d_avg,
                      const double                       alpha_scale)
    {
      // l_char: the constant one, or l_char^loc of (2.55).
      const double l_char =
        parameters.length_mode == CharacteristicLength::local
          ? (d_avg[cell[0]] + d_avg[cell[1]] + d_avg[cell[2]]) / 3.
          : parameters.l_char;
      return circumradius(X[cell[0]], X[cell[1]], X[cell[2]]) <=
             alpha_scale * parameters.alpha * l_char;
    }


    Mesh
    generate_alpha_shape_mesh(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const AlphaShapeParameters                     &parameters,
      const std::vector<double>                      &d_avg,
      const MeshRegion                                region,
      const std::function<double(const std::array<unsigned int, 3> &)>
        &alpha_scale)
    {
      Assert(parameters.alpha > 0., dealii::ExcMessage("alpha must be > 0."));
      // Braces: the assertion macros are blocks, not statements.
      if (parameters.length_mode == CharacteristicLength::local)
        {
          AssertThrow(d_avg.size() == X.size(),
                      dealii::ExcDimensionMismatch(d_avg.size(), X.size()));
        }
      else
        {
          Assert(parameters.l_char > 0.,
                 dealii::ExcMessage("l_char must be > 0."));
        }
      Mesh mesh;
      for (const auto &cell :
           constrained_delaunay_cells(X, constrained_edges, region))
        if (passes_alpha_test(X,
                              cell,
                              parameters,
                              d_avg,
                              alpha_scale ? alpha_scale(cell) : 1.0))
          mesh.cells.push_back(cell);
      canonicalize(mesh, X);
      extract_boundary(mesh);
      return mesh;
    }


    Mesh
    generate_body_meshes(
      const std::vector<Point2>                      &X,
      const std::vector<unsigned int>                &body,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const AlphaShapeParameters                     &parameters,
      const std::vector<double>                      &d_avg,
      const MeshRegion                                region,
      const std::function<double(const std::array<unsigned int, 3> &)>
        &alpha_scale)
    {
      AssertDimension(body.size(), X.size());
      const std::set<unsigned int> bodies(body.begin(), body.end());
      if (bodies.size() <= 1)
        return generate_alpha_shape_mesh(
          X, constrained_edges, parameters, d_avg, region, alpha_scale);

      Mesh mesh;
      for (const unsigned int b : bodies)
        {
          std::vector<unsigned int> global, local(X.size(), 0);
          std::vector<Point2>       X_b;
          std::vector<double>       d_avg_b;
          for (unsigned int i = 0; i < X.size(); ++i)
            if (body[i] == b)
              {
                local[i] = global.size();
                global.push_back(i);
                X_b.push_back(X[i]);
                if (!d_avg.empty())
                  d_avg_b.push_back(d_avg[i]);
              }
          std::vector<std::array<unsigned int, 2>> edges_b;
          for (const auto &[u, v] : constrained_edges)
            if (body[u] == b && body[v] == b)
              edges_b.push_back({{local[u], local[v]}});
          std::function<double(const std::array<unsigned int, 3> &)> scale_b;
          if (alpha_scale)
            scale_b = [&](const std::array<unsigned int, 3> &cell) {
              return alpha_scale(
                {{global[cell[0]], global[cell[1]], global[cell[2]]}});
            };
          const Mesh part = generate_alpha_shape_mesh(
            X_b, edges_b, parameters, d_avg_b, region, scale_b);
          for (const auto &cell : part.cells)
            mesh.cells.push_back(
              {{global[cell[0]], global[cell[1]], global[cell[2]]}});
        }
      canonicalize(mesh, X);
      extract_boundary(mesh);
      return mesh;
    }


    std::vector<std::array<unsigned int, 3>>
    constrained_delaunay_cells(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const MeshRegion                                region)
    {
      std::vector<std::pair<Kernel::Point_2, unsigned int>> points;
      points.reserve(X.size());
      for (unsigned int i = 0; i < X.size(); ++i)
        points.emplace_back(Kernel::Point_2(X[i][0], X[i][1]), i);

      CDT                             cdt;
      std::vector<CDT::Vertex_handle> vertex(X.size());
      const auto                      insert_points = [&]() {
        cdt.clear();
        cdt.insert(points.begin(), points.end());
        // CGAL keeps one vertex for coinciding points, so the others would
        // silently drop out of the mesh.
        std::fill(vertex.begin(), vertex.end(), CDT::Vertex_handle());
        for (const auto v : cdt.finite_vertex_handles())
          vertex[v->info()] = v;
        for (unsigned int i = 0; i < X.size(); ++i)
          AssertThrow(vertex[i] != CDT::Vertex_handle(),
                      dealii::ExcMessage("Point " + std::to_string(i) +
                                         " coincides with another point of "
                                                              "the cloud."));
      };
      insert_points();

      const bool enclosed_only = region == MeshRegion::inside_constraints;
      // Whether the constrained edges cross, and then which faces lie
      // inside by their winding number instead of by the flood fill.
      bool        constraints_cross = false;
      std::size_t e                 = 0;
      try
        {
          for (; e < constrained_edges.size(); ++e)
            {
              const auto &edge = constrained_edges[e];
              AssertIndexRange(edge[0], X.size());
              AssertIndexRange(edge[1], X.size());
              Assert(edge[0] != edge[1],
                     dealii::ExcMessage(
                       "A constrained edge needs two points."));
              cdt.insert_constraint(vertex[edge[0]], vertex[edge[1]]);
            }
        }
      catch (const CDT::Intersection_of_constraints_exception &)
        {
          if (!enclosed_only)
            throw std::runtime_error("The constrained edge " +
                                     std::to_string(constrained_edges[e][0]) +
                                     " - " +
                                     std::to_string(constrained_edges[e][1]) +
                                     " crosses another constrained edge.");
          // A previous boundary that crosses itself: parts of the body that
          // the step moved into each other (the two sides of a hole that
          // closes). The crossing edges separate nothing any more; the
          // others are kept.
          constraints_cross = true;
          const std::vector<bool> crossing =
            crossing_segments(X, constrained_edges);
          insert_points();
          for (e = 0; e < constrained_edges.size(); ++e)
            if (!crossing[e])
              cdt.insert_constraint(vertex[constrained_edges[e][0]],
                                    vertex[constrained_edges[e][1]]);
        }

      // With a previous boundary, the faces it encloses: those around which
      // it winds at least once (its loops are oriented with the body on
      // their left). Where no constraints cross, a flood fill from the
      // outside finds the winding numbers: crossing the constraint u -> v
      // from its left to its right lowers the winding number by one. A hole
      // whose sides the step moved through each other at once, so that its
      // loop turned round without crossing itself, winds twice: the
      // overlap of the two sides is material. Where constraints cross, the
      // winding number of each face's centroid.
      if (enclosed_only && !constraints_cross)
        {
          // Net number of constraints u -> v minus v -> u.
          std::unordered_map<std::uint64_t, int> directed;
          const auto key = [](const unsigned int u, const unsigned int v) {
            return (static_cast<std::uint64_t>(u) << 32) | v;
          };
          for (const auto &edge : constrained_edges)
            {
              ++directed[key(edge[0], edge[1])];
              --directed[key(edge[1], edge[0])];
            }
          for (const auto face : cdt.all_face_handles())
            face->info() = no_winding;
          std::vector<std::pair<CDT::Face_handle, int>> seeds = {
            {cdt.infinite_face(), 0}};
          while (!seeds.empty())
            {
              const auto [seed, winding] = seeds.back();
              seeds.pop_back();
              if (seed->info() != no_winding)
                continue;
              std::vector<CDT::Face_handle> front = {seed};
              seed->info()                        = winding;
              while (!front.empty())
                {
                  const CDT::Face_handle face = front.back();
                  front.pop_back();
                  for (int i = 0; i < 3; ++i)
                    {
                      const CDT::Face_handle neighbour = face->neighbor(i);
                      if (neighbour->info() != no_winding)
                        continue;
                      if (!cdt.is_constrained(CDT::Edge(face, i)))
                        {
                          neighbour->info() = winding;
                          front.push_back(neighbour);
                          continue;
                        }
                      // The face lies to the left of u -> v, the edge
                      // opposite its vertex i.
                      const auto found =
                        directed.find(key(face->vertex(cdt.ccw(i))->info(),
                                          face->vertex(cdt.cw(i))->info()));
                      // A part of a constraint that CGAL split at a point
                      // on it: its direction is unknown, count it as a
                      // crossing into or out of the body.
                      const int step = found != directed.end() ? found->second
                                       : winding >= 1          ? 1
                                                               : -1;
                      seeds.emplace_back(neighbour, winding - step);
                    }
                }
            }
        }
      else if (enclosed_only)
        for (const auto face : cdt.finite_face_handles())
          face->info() = winding_number(X,
                                        constrained_edges,
                                        (X[face->vertex(0)->info()] +
                                         X[face->vertex(1)->info()] +
                                         X[face->vertex(2)->info()]) /
                                          3.);

      std::vector<std::array<unsigned int, 3>> cells;
      for (const auto face : cdt.finite_face_handles())
        if (!enclosed_only || face->info() >= 1)
          cells.push_back({{face->vertex(0)->info(),
                            face->vertex(1)->info(),
                            face->vertex(2)->info()}});
      return cells;
    }


    dealii::types::boundary_id
    edge_boundary_id(const std::uint8_t tags_a, const std::uint8_t tags_b)
    {
      const unsigned int shared = tags_a & tags_b;
      for (unsigned int k = 0; k < 8; ++k)
        if (shared & (1u << k))
          return 1 + k;
      return 0;
    }


    void
    build_triangulation(const std::vector<Point2>       &X,
                        const Mesh                      &mesh,
                        const std::vector<std::uint8_t> &boundary_tags,
                        dealii::Triangulation<2>        &triangulation)
    {
      AssertDimension(boundary_tags.size(), X.size());

      std::vector<dealii::CellData<2>> cells(mesh.cells.size(),
                                             dealii::CellData<2>(3));
      for (std::size_t k = 0; k < mesh.cells.size(); ++k)
        for (unsigned int v = 0; v < 3; ++v)
          {
            AssertIndexRange(mesh.cells[k][v], X.size());
            cells[k].vertices[v] = mesh.cells[k][v];
          }

      triangulation.clear();
      triangulation.create_triangulation(X, cells, dealii::SubCellData());

      for (const auto &cell : triangulation.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            face->set_boundary_id(
              edge_boundary_id(boundary_tags[face->vertex_index(0)],
                               boundary_tags[face->vertex_index(1)]));
    }
  } // namespace remeshing
} // namespace surfin
