#include <deal.II/base/exceptions.h>

#include <surfin/base/input_error.h>
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/contact_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace surfin
{
  namespace remeshing
  {
    void
    ContactMeshParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("alpha",
                        "6",
                        dealii::Patterns::Double(0),
                        "alpha of the reverse alpha test of the contact "
                        "mesh (section 4.3.4): contact triangles with a "
                        "circumradius above alpha l_char^glob (4.49) in the "
                        "shrunk placements are dropped. The thesis uses 6.");
      prm.declare_entry(
        "size measure",
        "base distance",
        dealii::Patterns::Selection("base distance|circumradius"),
        "What the reverse alpha test compares with alpha l_char^glob. "
        "circumradius: the test (2.53) as in the thesis; the flat triangles "
        "of a closed contact have a circumradius of about L^2 / (8 gap) and "
        "fail it where the shrunk gap is small, which leaves holes in the "
        "contact mesh. base distance: the distance of the opposite node from "
        "the base side, which is small exactly where the bodies are close "
        "(tests/remeshing/contact_mesh compares both).");
      prm.declare_entry("initial shrinkage",
                        "0.01",
                        dealii::Patterns::Double(0),
                        "First depth by which the boundary points move "
                        "inwards for the contact CDT, as a fraction of the "
                        "local element height (the thesis: 1/100); doubled "
                        "until the CDT succeeds.");
      prm.declare_entry("maximum doublings",
                        "8",
                        dealii::Patterns::Integer(0, 30),
                        "How often the shrinkage doubles before the contact "
                        "mesh generation fails (the step is then repeated "
                        "with a smaller time step).");
      prm.declare_entry("self contact",
                        "false",
                        dealii::Patterns::Bool(),
                        "Whether contact triangles may join a body to "
                        "itself (section 4.3.5).");
    }


    void
    ContactMeshParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      alpha             = prm.get_double("alpha");
      initial_shrinkage = prm.get_double("initial shrinkage");
      max_doublings     = prm.get_integer("maximum doublings");
      self_contact      = prm.get_bool("self contact");
      size_measure      = prm.get("size measure") == "circumradius"
                            ? ContactSizeMeasure::circumradius
                            : ContactSizeMeasure::base_distance;
      require_parameter(alpha > 0.0, "alpha", "must be positive");
      require_parameter(initial_shrinkage > 0.0 && initial_shrinkage < 0.5,
                        "initial shrinkage",
                        "must lie in (0, 0.5): the shrunk boundary must stay "
                        "inside its cells");
    }


    namespace
    {
      std::uint64_t
      edge_key(const unsigned int a, const unsigned int b)
      {
        return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      }

      /// A boundary edge a -> b of the bulk mesh (body on its left).
      struct BoundaryEdge
      {
        unsigned int a, b;
        unsigned int cell;
        Vector2      normal;
        double       height;
      };
    } // namespace


    unsigned int
    first_point_inside_other_body(const std::vector<Point2>       &X,
                                  const Mesh                      &mesh,
                                  const std::vector<unsigned int> &body)
    {
      unsigned int first = dealii::numbers::invalid_unsigned_int;
      for (const auto &cell : mesh.cells)
        {
          const Point2 &a = X[cell[0]], &b = X[cell[1]], &c = X[cell[2]];
          const double  area2 =
            (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
          // Strictly inside: every edge sees the point on its left by more
          // than round-off.
          const double tolerance = 1e-10 * std::abs(area2);
          const auto   left_of =
            [&](const Point2 &u, const Point2 &v, const Point2 &x) {
              return (v[0] - u[0]) * (x[1] - u[1]) -
                       (x[0] - u[0]) * (v[1] - u[1]) >
                     tolerance;
            };
          const double x_min = std::min({a[0], b[0], c[0]}),
                       x_max = std::max({a[0], b[0], c[0]}),
                       y_min = std::min({a[1], b[1], c[1]}),
                       y_max = std::max({a[1], b[1], c[1]});
          for (unsigned int p = 0; p < std::min<std::size_t>(first, X.size());
               ++p)
            if (body[p] != body[cell[0]] && X[p][0] > x_min &&
                X[p][0] < x_max && X[p][1] > y_min && X[p][1] < y_max &&
                left_of(a, b, X[p]) && left_of(b, c, X[p]) &&
                left_of(c, a, X[p]))
              first = p;
        }
      return first;
    }


    namespace
    {
      /// The boundary edges of a bulk mesh with their cells, outward
      /// normals and heights, and its boundary points with their frames.
      struct BoundaryGeometry
      {
        std::vector<BoundaryEdge>             edges;
        std::map<std::uint64_t, unsigned int> edge_index;
        /// The index of a boundary point in frames.points.
        std::map<unsigned int, unsigned int> local;
        BoundaryPointFrames                  frames;
      };

      BoundaryGeometry
      boundary_geometry(const std::vector<Point2> &X, const Mesh &bulk)
      {
        // The bulk cell of each directed cell edge (cells are
        // counter-clockwise, so a boundary edge a -> b is an edge a -> b of
        // its cell).
        std::map<std::pair<unsigned int, unsigned int>, unsigned int> owner;
        for (unsigned int c = 0; c < bulk.cells.size(); ++c)
          for (unsigned int k = 0; k < 3; ++k)
            owner[{bulk.cells[c][k], bulk.cells[c][(k + 1) % 3]}] = c;

        BoundaryGeometry geometry;
        auto            &frames = geometry.frames;
        for (const auto &[a, b] : bulk.boundary_edges)
          {
            BoundaryEdge edge;
            edge.a               = a;
            edge.b               = b;
            edge.cell            = owner.at({a, b});
            const Vector2 t      = X[b] - X[a];
            const double  length = t.norm();
            edge.normal          = Vector2({t[1] / length, -t[0] / length});
            const auto   &cell   = bulk.cells[edge.cell];
            const Point2 &p0 = X[cell[0]], &p1 = X[cell[1]], &p2 = X[cell[2]];
            const double  area2 = (p1[0] - p0[0]) * (p2[1] - p0[1]) -
                                 (p2[0] - p0[0]) * (p1[1] - p0[1]);
            edge.height                         = area2 / length;
            geometry.edge_index[edge_key(a, b)] = geometry.edges.size();
            geometry.edges.push_back(edge);
            for (const unsigned int p : {a, b})
              {
                const auto [it, inserted] =
                  geometry.local.emplace(p, frames.points.size());
                if (inserted)
                  {
                    frames.points.push_back(p);
                    frames.normal.emplace_back();
                    frames.height.push_back(std::numeric_limits<double>::max());
                  }
                const unsigned int i = it->second;
                frames.normal[i] += edge.normal;
                frames.height[i] = std::min(frames.height[i], edge.height);
              }
          }
        for (auto &v : frames.normal)
          v /= std::max(v.norm(), 1e-300);
        return geometry;
      }
    } // namespace


    BoundaryPointFrames
    boundary_point_frames(const std::vector<Point2> &X, const Mesh &bulk)
    {
      return boundary_geometry(X, bulk).frames;
    }


    std::vector<Vector2>
    self_contact_offsets(const std::vector<Point2>       &X,
                         const Mesh                      &bulk,
                         const ContactMesh               &contact,
                         const std::vector<unsigned int> &body,
                         const double                     fraction)
    {
      std::vector<Vector2>   offsets(X.size());
      std::set<unsigned int> candidates;
      for (const auto &cell : contact.cells)
        if (body[cell.nodes[0]] == body[cell.nodes[1]] &&
            body[cell.nodes[0]] == body[cell.nodes[2]])
          candidates.insert(cell.nodes.begin(), cell.nodes.end());
      if (candidates.empty())
        return offsets;
      const BoundaryPointFrames frames = boundary_point_frames(X, bulk);
      for (unsigned int i = 0; i < frames.points.size(); ++i)
        if (candidates.count(frames.points[i]) > 0)
          offsets[frames.points[i]] =
            -fraction * frames.height[i] * frames.normal[i];
      return offsets;
    }


    ContactMesh
    generate_contact_mesh(const std::vector<Point2>       &X,
                          const Mesh                      &bulk,
                          const std::vector<unsigned int> &body,
                          const ContactMeshParameters     &parameters)
    {
      const BoundaryGeometry geometry   = boundary_geometry(X, bulk);
      const auto            &edges      = geometry.edges;
      const auto            &edge_index = geometry.edge_index;
      const auto            &local      = geometry.local;
      const auto            &points     = geometry.frames.points;
      const auto            &normal     = geometry.frames.normal;
      const auto            &height     = geometry.frames.height;
      const unsigned int     n          = points.size();
      std::vector<std::array<unsigned int, 2>> constraints;
      for (const auto &edge : edges)
        constraints.push_back({{local.at(edge.a), local.at(edge.b)}});

      ContactMesh                              result;
      std::vector<Point2>                      Y(n);
      std::vector<std::array<unsigned int, 3>> triangles;
      double                                   s = parameters.initial_shrinkage;
      bool                                     success = false;
      for (unsigned int k = 0; k <= parameters.max_doublings && !success;
           ++k, s *= 2.0)
        {
          for (unsigned int p = 0; p < n; ++p)
            Y[p] = X[points[p]] - s * height[p] * normal[p];
          try
            {
              triangles = constrained_delaunay_cells(Y, constraints);
            }
          catch (const std::runtime_error &)
            {
              continue;
            }
          catch (const dealii::ExceptionBase &)
            {
              // Two shrunk points coincide.
              continue;
            }
          // A constraint that runs through a point is split there: the
          // boundary edge is then no edge of the CDT.
          std::set<std::uint64_t> cdt_edges;
          for (const auto &t : triangles)
            for (unsigned int i = 0; i < 3; ++i)
              cdt_edges.insert(edge_key(t[i], t[(i + 1) % 3]));
          success =
            std::all_of(constraints.begin(),
                        constraints.end(),
                        [&](const std::array<unsigned int, 2> &e) {
                          return cdt_edges.count(edge_key(e[0], e[1])) == 1;
                        });
          if (success)
            result.shrinkage = s;
        }
      if (!success)
        throw ContactMeshFailure(
          "no contact mesh: the shrunk boundaries still cross after " +
          std::to_string(parameters.max_doublings) +
          " doublings of the shrinkage");

      // The filters of section 4.3.4.
      std::vector<std::pair<unsigned int, unsigned int>> candidates;
      for (unsigned int t = 0; t < triangles.size(); ++t)
        {
          const auto  &tri        = triangles[t];
          unsigned int n_boundary = 0, base = 0, opposite = 0;
          for (unsigned int i = 0; i < 3; ++i)
            {
              const auto it = edge_index.find(
                edge_key(points[tri[i]], points[tri[(i + 1) % 3]]));
              if (it != edge_index.end())
                {
                  ++n_boundary;
                  base     = it->second;
                  opposite = tri[(i + 2) % 3];
                }
            }
          if (n_boundary != 1)
            continue;
          const BoundaryEdge &edge = edges[base];
          const unsigned int  a = local.at(edge.a), b = local.at(edge.b);
          // The normal of the shrunk base side, outward as the boundary is
          // oriented (the thesis takes its sign from the mean of the vertex
          // normals, which is the same for a boundary that is not folded).
          const Vector2 outward({Y[b][1] - Y[a][1], Y[a][0] - Y[b][0]});
          const Point2  middle = Y[a] + 0.5 * (Y[b] - Y[a]);
          if (!((Y[opposite] - middle) * outward > 0.0))
            continue;
          // Facing surfaces only: the opposite node's vertex normal points
          // against the base side's. Without this filter a side of one
          // body in line with a side of the other (two symmetry edges on
          // the same line, the corners of stacked blocks) gives flat
          // triangles whose gap is zero by geometry, and the lateral stress
          // of the base body makes them active.
          if (!(normal[opposite] * edge.normal < 0.0))
            continue;
          if (!parameters.self_contact &&
              body[points[opposite]] == body[edge.a])
            continue;
          candidates.emplace_back(base, opposite);
        }

      // (4.49) from the candidates' base sides: the surface mesh of the
      // bodies where they may touch. (The candidates' other edges span the
      // gap, so that l_char would grow with it and the test would keep the
      // triangles across any gap.)
      std::set<unsigned int> bases;
      for (const auto &candidate : candidates)
        bases.insert(candidate.first);
      if (bases.empty())
        return result;
      double sum = 0.0, shortest = std::numeric_limits<double>::max();
      for (const unsigned int base : bases)
        {
          const double length =
            (Y[local.at(edges[base].b)] - Y[local.at(edges[base].a)]).norm();
          sum += length;
          shortest = std::min(shortest, length);
        }
      result.characteristic_length =
        (2.0 * sum / bases.size() + shortest) / 3.0;

      for (const auto &[base, c] : candidates)
        {
          const BoundaryEdge &edge = edges[base];
          const Point2 &y_a = Y[local.at(edge.a)], &y_b = Y[local.at(edge.b)];
          double        size;
          if (parameters.size_measure == ContactSizeMeasure::circumradius)
            size = circumradius(y_a, y_b, Y[c]);
          else
            {
              // Distance of c from the base segment.
              const Vector2 l = y_b - y_a;
              const double t = std::clamp((Y[c] - y_a) * l / (l * l), 0.0, 1.0);
              size           = (Y[c] - (y_a + t * l)).norm();
            }
          if (size > parameters.alpha * result.characteristic_length)
            continue;
          result.cells.push_back(
            ContactCell{{{edge.a, edge.b, points[c]}}, edge.cell});
        }
      std::sort(result.cells.begin(),
                result.cells.end(),
                [](const ContactCell &x, const ContactCell &y) {
                  return x.nodes < y.nodes;
                });
      return result;
    }
  } // namespace remeshing
} // namespace surfin
