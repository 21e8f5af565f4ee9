#include <deal.II/base/exceptions.h>
#include <deal.II/base/types.h>

#include <surfin/remeshing/point_cloud.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>

namespace surfin
{
  namespace remeshing
  {
    namespace
    {
      /// The directed edges a -> b of counter-clockwise cells with the third
      /// vertex of their cell, grouped by a (a counting sort, so no hashing):
      /// a point has only a few.
      class DirectedEdges
      {
      public:
        /// Throws if an edge belongs to two cells in the same direction, for
        /// the first such edge in the order of the cells.
        explicit DirectedEdges(
          const std::vector<std::array<unsigned int, 3>> &cells)
        {
          unsigned int n_points = 0;
          for (const auto &cell : cells)
            n_points =
              std::max(n_points,
                       *std::max_element(cell.begin(), cell.end()) + 1);
          start.assign(n_points + 1, 0);
          for (const auto &cell : cells)
            for (const unsigned int a : cell)
              ++start[a + 1];
          std::partial_sum(start.begin(), start.end(), start.begin());

          std::vector<unsigned int> end(start.begin(), start.end() - 1);
          entries.resize(3 * cells.size());
          for (const auto &cell : cells)
            for (unsigned int k = 0; k < 3; ++k)
              {
                const unsigned int a = cell[k], b = cell[(k + 1) % 3];
                AssertThrow(
                  std::none_of(entries.begin() + start[a],
                               entries.begin() + end[a],
                               [b](const auto &entry) {
                                 return entry.first == b;
                               }),
                  dealii::ExcMessage(
                    "The edge " + std::to_string(a) + " -> " +
                    std::to_string(b) +
                    " belongs to two cells with the same orientation: the "
                    "cells must be counter-clockwise and must not overlap."));
                entries[end[a]++] = {b, cell[(k + 2) % 3]};
              }
        }

        /// The third vertex of the cell of the edge a -> b, or
        /// numbers::invalid_unsigned_int if no cell has that edge.
        unsigned int
        third_vertex(const unsigned int a, const unsigned int b) const
        {
          if (a + 1 >= start.size())
            return dealii::numbers::invalid_unsigned_int;
          for (unsigned int i = start[a]; i < start[a + 1]; ++i)
            if (entries[i].first == b)
              return entries[i].second;
          return dealii::numbers::invalid_unsigned_int;
        }

      private:
        std::vector<unsigned int>                          start;
        std::vector<std::pair<unsigned int, unsigned int>> entries;
      };


      // Twice the signed area of the triangle (a, b, c), positive if it is
      // counter-clockwise.
      double
      twice_signed_area(const Point2 &a, const Point2 &b, const Point2 &c)
      {
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      }
    } // namespace


    void
    PointCloud::resize(const std::size_t n)
    {
      X.resize(n);
      u.resize(n);
      velocity.resize(n);
      stress_rate.resize(n);
      d_avg.resize(n, 0.);
      // New points are undeformed.
      phi.resize(n, 1.);
      temperature.resize(n, 0.);
      reference_nodal_force.resize(n);
      boundary_tags.resize(n, 0);
      group.resize(n, 0);
    }


    unsigned int
    PointCloud::add_point(const Point2 &x, const std::uint8_t tags)
    {
      const unsigned int index = size();
      resize(index + 1);
      X[index]             = x;
      boundary_tags[index] = tags;
      return index;
    }


    std::vector<unsigned int>
    PointCloud::compact(const std::vector<bool> &keep)
    {
      AssertDimension(keep.size(), size());

      std::vector<unsigned int> new_index(
        size(), dealii::numbers::invalid_unsigned_int);
      unsigned int n_kept = 0;
      for (unsigned int i = 0; i < size(); ++i)
        if (keep[i])
          {
            // Moving forward in place is safe: n_kept <= i.
            for_each_point_array(*this, [&](auto &array) {
              array[n_kept] = array[i];
            });
            new_index[i] = n_kept;
            ++n_kept;
          }
      resize(n_kept);
      return new_index;
    }


    bool
    remove_unused_points(PointCloud &cloud, Mesh &mesh)
    {
      std::vector<bool> used(cloud.size(), false);
      for (const auto &cell : mesh.cells)
        for (const unsigned int p : cell)
          used[p] = true;
      if (std::find(used.begin(), used.end(), false) == used.end())
        return false;
      const auto new_index = cloud.compact(used);
      for (auto &cell : mesh.cells)
        for (auto &p : cell)
          p = new_index[p];
      for (auto &edge : mesh.boundary_edges)
        for (auto &p : edge)
          p = new_index[p];
      return true;
    }


    std::vector<unsigned int>
    previous_cell_indices(const Mesh                      &previous,
                          const std::vector<unsigned int> &new_index,
                          const Mesh                      &mesh)
    {
      constexpr unsigned int invalid = dealii::numbers::invalid_unsigned_int;
      std::vector<std::pair<std::array<unsigned int, 3>, unsigned int>>
        old_cells;
      old_cells.reserve(previous.cells.size());
      for (unsigned int c = 0; c < previous.cells.size(); ++c)
        {
          std::array<unsigned int, 3> mapped = previous.cells[c];
          bool                        kept   = true;
          if (!new_index.empty())
            for (auto &p : mapped)
              {
                p    = new_index[p];
                kept = kept && p != invalid;
              }
          if (kept)
            old_cells.emplace_back(mapped, c);
        }
      // Both lists are sorted: one merging pass.
      std::vector<unsigned int> origin(mesh.cells.size(), invalid);
      auto                      old = old_cells.begin();
      for (unsigned int c = 0; c < mesh.cells.size(); ++c)
        {
          while (old != old_cells.end() && old->first < mesh.cells[c])
            ++old;
          if (old != old_cells.end() && old->first == mesh.cells[c])
            origin[c] = old->second;
        }
      return origin;
    }


    void
    canonicalize(Mesh &mesh, const std::vector<Point2> &X)
    {
      using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

      for (auto &cell : mesh.cells)
        {
          AssertIndexRange(*std::max_element(cell.begin(), cell.end()),
                           X.size());

          // The orientation of a sliver computed in floating point may have
          // the wrong sign, so use CGAL's exact predicate: reversing a
          // correct cell would turn it inside out.
          const auto to_cgal = [&X](const unsigned int i) {
            return Kernel::Point_2(X[i][0], X[i][1]);
          };
          if (CGAL::orientation(to_cgal(cell[0]),
                                to_cgal(cell[1]),
                                to_cgal(cell[2])) == CGAL::CLOCKWISE)
            std::swap(cell[1], cell[2]);

          std::rotate(cell.begin(),
                      std::min_element(cell.begin(), cell.end()),
                      cell.end());
        }
      std::sort(mesh.cells.begin(), mesh.cells.end());
    }


    void
    extract_boundary(Mesh &mesh)
    {
      // For every directed edge a -> b of a (counter-clockwise) cell the
      // third vertex of that cell. An edge used twice in the same direction
      // means inconsistently oriented or overlapping cells.
      const DirectedEdges directed_edges(mesh.cells);
      const auto has_edge = [&](const unsigned int a, const unsigned int b) {
        return directed_edges.third_vertex(a, b) !=
               dealii::numbers::invalid_unsigned_int;
      };

      // A directed edge whose reverse belongs to no cell is used exactly
      // once; the cell lies to its left. Sorting makes the result
      // independent of the order of the cells.
      std::vector<std::array<unsigned int, 2>> edges;
      for (const auto &cell : mesh.cells)
        for (unsigned int k = 0; k < 3; ++k)
          if (!has_edge(cell[(k + 1) % 3], cell[k]))
            edges.push_back({{cell[k], cell[(k + 1) % 3]}});
      std::sort(edges.begin(), edges.end());

      // The successor of the boundary edge u -> v: starting in the cell of
      // u -> v, turn clockwise around v from cell to cell across interior
      // edges until the outgoing edge v -> w of the current cell is a
      // boundary edge. This stays within the fan of cells that contains
      // u -> v, so at a pinch point (a vertex with several outgoing boundary
      // edges) the loop continues with the outgoing edge that is first
      // clockwise from v -> u, and bodies touching in one vertex get
      // separate loops.
      const auto successor = [&](const std::array<unsigned int, 2> &edge) {
        const unsigned int v = edge[1];
        unsigned int       w = directed_edges.third_vertex(edge[0], v);
        for (std::size_t n_steps = 0;; ++n_steps)
          {
            const unsigned int next = directed_edges.third_vertex(w, v);
            if (next == dealii::numbers::invalid_unsigned_int)
              break;
            AssertThrow(n_steps < mesh.cells.size(),
                        dealii::ExcMessage("The cells around vertex " +
                                           std::to_string(v) +
                                           " form a closed fan although one "
                                           "of its edges is a boundary edge."));
            w = next;
          }
        return std::array<unsigned int, 2>{{v, w}};
      };

      // Each loop starts at its smallest edge, and the loops are ordered by
      // their first edges.
      std::vector<bool> visited(edges.size(), false);
      mesh.boundary_edges.clear();
      mesh.loop_starts.clear();
      for (std::size_t first = 0; first < edges.size(); ++first)
        if (!visited[first])
          {
            mesh.loop_starts.push_back(mesh.boundary_edges.size());
            std::array<unsigned int, 2> edge = edges[first];
            do
              {
                const std::size_t index =
                  std::lower_bound(edges.begin(), edges.end(), edge) -
                  edges.begin();
                Assert(index < edges.size() && edges[index] == edge,
                       dealii::ExcInternalError());
                AssertThrow(!visited[index],
                            dealii::ExcMessage(
                              "The boundary edges do not form closed loops."));
                visited[index] = true;
                mesh.boundary_edges.push_back(edge);
                edge = successor(edge);
              }
            while (edge != edges[first]);
          }
      mesh.loop_starts.push_back(mesh.boundary_edges.size());
    }


    double
    circumradius(const Point2 &a, const Point2 &b, const Point2 &c)
    {
      // R = |ab| |bc| |ca| / (4 area); infinite for collinear points, which
      // every alpha test then rejects.
      return a.distance(b) * b.distance(c) * c.distance(a) /
             (2. * std::abs(twice_signed_area(a, b, c)));
    }


    double
    inradius(const Point2 &a, const Point2 &b, const Point2 &c)
    {
      // r = 2 area / perimeter.
      return std::abs(twice_signed_area(a, b, c)) /
             (a.distance(b) + b.distance(c) + c.distance(a));
    }


    std::vector<double>
    average_neighbour_distance(const std::vector<Point2> &X, const Mesh &mesh)
    {
      // The neighbours of each point (every cell gives each of its corners
      // the other two), in compressed rows; interior edges come twice.
      std::vector<unsigned int> row_start(X.size() + 1, 0);
      for (const auto &cell : mesh.cells)
        for (const unsigned int p : cell)
          {
            AssertIndexRange(p, X.size());
            row_start[p + 1] += 2;
          }
      for (std::size_t p = 0; p < X.size(); ++p)
        row_start[p + 1] += row_start[p];
      std::vector<unsigned int> neighbours(row_start.back());
      std::vector<unsigned int> fill(row_start.begin(), row_start.end() - 1);
      for (const auto &cell : mesh.cells)
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int p  = cell[k];
            neighbours[fill[p]++] = cell[(k + 1) % 3];
            neighbours[fill[p]++] = cell[(k + 2) % 3];
          }

      // Each neighbour once, in increasing order (the summation order does
      // not depend on the order of the cells).
      std::vector<double> d_avg(X.size(), 0.);
      for (std::size_t p = 0; p < X.size(); ++p)
        {
          const auto begin = neighbours.begin() + row_start[p];
          const auto end   = neighbours.begin() + row_start[p + 1];
          std::sort(begin, end);
          const auto   unique_end = std::unique(begin, end);
          unsigned int n          = 0;
          for (auto q = begin; q != unique_end; ++q, ++n)
            d_avg[p] += X[std::min<std::size_t>(p, *q)].distance(
              X[std::max<std::size_t>(p, *q)]);
          if (n > 0)
            d_avg[p] /= n;
        }
      return d_avg;
    }
    std::vector<unsigned int>
    connected_part_of_cells(const Mesh &mesh)
    {
      unsigned int n_points = 0;
      for (const auto &cell : mesh.cells)
        for (const unsigned int p : cell)
          n_points = std::max(n_points, p + 1);
      // Union-find over the points of the cells.
      std::vector<unsigned int> root(n_points);
      std::iota(root.begin(), root.end(), 0u);
      const std::function<unsigned int(unsigned int)> find =
        [&](unsigned int p) {
          while (root[p] != p)
            p = root[p] = root[root[p]];
          return p;
        };
      for (const auto &cell : mesh.cells)
        for (unsigned int k = 1; k < 3; ++k)
          root[find(cell[k])] = find(cell[0]);
      std::vector<unsigned int> part(mesh.cells.size());
      for (std::size_t c = 0; c < mesh.cells.size(); ++c)
        part[c] = find(mesh.cells[c][0]);
      return part;
    }


    unsigned int
    n_connected_parts(const Mesh &mesh, const unsigned int min_cells)
    {
      std::map<unsigned int, unsigned int> cells_of_part;
      for (const unsigned int part : connected_part_of_cells(mesh))
        ++cells_of_part[part];
      return std::count_if(cells_of_part.begin(),
                           cells_of_part.end(),
                           [&](const auto &part) {
                             return part.second >= min_cells;
                           });
    }


    unsigned int
    remove_parts_outside(const std::vector<Point2>   &X,
                         const std::array<double, 2> &x_range,
                         const std::array<double, 2> &y_range,
                         Mesh                        &mesh)
    {
      const auto unbounded = [](const std::array<double, 2> &range) {
        return std::isinf(range[0]) && range[0] < 0 && std::isinf(range[1]) &&
               range[1] > 0;
      };
      if (unbounded(x_range) && unbounded(y_range))
        return 0;
      const std::vector<unsigned int> part = connected_part_of_cells(mesh);
      std::set<unsigned int>          inside;
      for (std::size_t c = 0; c < mesh.cells.size(); ++c)
        for (const unsigned int p : mesh.cells[c])
          if (X[p][0] >= x_range[0] && X[p][0] <= x_range[1] &&
              X[p][1] >= y_range[0] && X[p][1] <= y_range[1])
            inside.insert(part[c]);
      std::vector<std::array<unsigned int, 3>> kept;
      for (std::size_t c = 0; c < mesh.cells.size(); ++c)
        if (inside.count(part[c]) > 0)
          kept.push_back(mesh.cells[c]);
      const unsigned int n_removed = mesh.cells.size() - kept.size();
      if (n_removed > 0)
        {
          mesh.cells = std::move(kept);
          extract_boundary(mesh);
        }
      return n_removed;
    }
  } // namespace remeshing
} // namespace surfin
