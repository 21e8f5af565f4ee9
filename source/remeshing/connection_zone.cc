#include <surfin/base/input_error.h>
#include <surfin/remeshing/connection_zone.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace surfin
{
  namespace remeshing
  {
    ElementGroup
    element_group(const std::array<unsigned int, 3> &cell,
                  const std::vector<unsigned int>   &point_group)
    {
      unsigned int sum = 0;
      for (const unsigned int p : cell)
        {
          const unsigned int g = point_group[p];
          if (g != plate_group && g != stream_group)
            throw std::invalid_argument(
              "element_group: point " + std::to_string(p) + " has group " +
              std::to_string(g) + ", neither plate (1) nor stream (2)");
          sum += g;
        }
      return sum == 3   ? ElementGroup::plate
             : sum == 6 ? ElementGroup::stream
                        : ElementGroup::connection;
    }


    void
    ConnectionZoneParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "method",
        "progression",
        dealii::Patterns::Selection("reduced alpha|threshold|progression"),
        "Meshing of the connection elements between baseplate and stream "
        "(section 5.2): 'reduced alpha' tests them with a smaller alpha; "
        "'threshold' keeps those whose corners all lie at most the gap "
        "height above the plate surface; 'progression' applies the "
        "threshold at the front of the connection and the standard alpha "
        "test behind it (the thesis' choice: a thin, closed zone, figure "
        "5.5).");
      prm.declare_entry("reduced alpha",
                        "0.7",
                        dealii::Patterns::Double(0),
                        "alpha of the connection elements for 'reduced "
                        "alpha'.");
      prm.declare_entry("gap height",
                        "0.0125",
                        dealii::Patterns::Double(0),
                        "h_gap of 'threshold' and 'progression' (mm); the "
                        "thesis uses the stream's l_seed.");
      prm.declare_entry("surface height",
                        "0",
                        dealii::Patterns::Double(),
                        "Height y of the baseplate's top surface (mm), from "
                        "which the gap height is measured.");
      prm.declare_entry("centre line",
                        "0",
                        dealii::Patterns::Double(),
                        "x of the stream's centre line (the symmetry line, "
                        "mm), from which the progression front is "
                        "measured.");
    }


    void
    ConnectionZoneParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string name = prm.get("method");
      method                 = name == "reduced alpha" ? Method::reduced_alpha
                               : name == "threshold"   ? Method::threshold
                                                       : Method::progression;
      reduced_alpha          = get_positive_double(prm, "reduced alpha");
      gap_height             = get_positive_double(prm, "gap height");
      surface_height         = prm.get_double("surface height");
      centre_line            = prm.get_double("centre line");
    }


    Mesh
    generate_connected_mesh(
      const std::vector<Point2>                      &X,
      const std::vector<unsigned int>                &point_group,
      const std::vector<std::array<unsigned int, 2>> &constrained_edges,
      const AlphaShapeParameters                     &alpha_shape,
      const ConnectionZoneParameters                 &connection,
      const std::vector<double>                      &d_avg,
      const MeshRegion                                region)
    {
      AssertDimension(point_group.size(), X.size());
      using Method         = ConnectionZoneParameters::Method;
      const auto below_gap = [&](const std::array<unsigned int, 3> &cell) {
        return std::all_of(cell.begin(), cell.end(), [&](const unsigned int p) {
          return X[p][1] <= connection.surface_height + connection.gap_height;
        });
      };
      const auto distance = [&](const unsigned int p) {
        return std::abs(X[p][0] - connection.centre_line);
      };
      AlphaShapeParameters reduced = alpha_shape;
      reduced.alpha                = connection.reduced_alpha;

      Mesh                                     mesh;
      std::vector<std::array<unsigned int, 3>> behind_front;
      double                                   front = -1.0;
      std::vector<std::array<unsigned int, 3>> candidates;
      try
        {
          candidates = constrained_delaunay_cells(X, constrained_edges, region);
        }
      catch (const std::runtime_error &)
        {
          // The previous boundary crossed itself: in a fold or within one
          // body, its crossing edges are left out. The melt run into the
          // plate stays a failure, which a smaller step avoids.
          candidates = constrained_delaunay_cells(
            X,
            without_self_crossings(X, point_group, constrained_edges),
            region);
        }
      for (const auto &cell : candidates)
        {
          if (element_group(cell, point_group) != ElementGroup::connection)
            {
              if (passes_alpha_test(X, cell, alpha_shape, d_avg))
                mesh.cells.push_back(cell);
              continue;
            }
          switch (connection.method)
            {
              case Method::reduced_alpha:
                if (passes_alpha_test(X, cell, reduced, d_avg))
                  mesh.cells.push_back(cell);
                break;
              case Method::threshold:
                if (below_gap(cell))
                  mesh.cells.push_back(cell);
                break;
              case Method::progression:
                if (below_gap(cell))
                  {
                    mesh.cells.push_back(cell);
                    for (const unsigned int p : cell)
                      front = std::max(front, distance(p));
                  }
                else if (passes_alpha_test(X, cell, alpha_shape, d_avg))
                  behind_front.push_back(cell);
                break;
            }
        }
      // Progression: the alpha-test elements that lie behind the front.
      for (const auto &cell : behind_front)
        if (std::all_of(cell.begin(), cell.end(), [&](const unsigned int p) {
              return distance(p) <= front;
            }))
          mesh.cells.push_back(cell);
      canonicalize(mesh, X);
      extract_boundary(mesh);
      return mesh;
    }
  } // namespace remeshing
} // namespace surfin
