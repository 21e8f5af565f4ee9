#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cstdint>
#include <vector>

namespace surfin
{
  namespace remeshing
  {
    using Point2  = dealii::Point<2>;
    using Vector2 = dealii::Tensor<1, 2>;

    /**
     * The particles of a 2d PFEM body and the data each one carries between
     * remeshes. Index i of every array belongs to point i; the deal.II
     * triangulation built from it has vertex i at point i.
     */
    struct PointCloud
    {
      /// Placements X_n in the previous configuration B_n.
      std::vector<Point2> X;
      /// Total displacement u_n from the reference configuration B_0.
      std::vector<Vector2> u;
      /// Velocity at t_n.
      std::vector<Vector2> velocity;
      /// Rate of the in-plane Cauchy stress over the step that ended at
      /// t_n, averaged from the adjacent cells: the traction history of the
      /// contact prediction (4.47) (zero where it is not used).
      std::vector<dealii::SymmetricTensor<2, 2>> stress_rate;
      /// Average distance to the neighbours in the previous mesh, (2.54).
      std::vector<double> d_avg;
      /// Nodal volume dilatation phi of the u-phi (P1P1) element (1 =
      /// undeformed).
      std::vector<double> phi;
      /// Temperature theta_n of a thermo-mechanical body (unused, 0,
      /// elsewhere).
      std::vector<double> temperature;
      /// Dead-load nodal force at full load (scaled with the load factor).
      std::vector<Vector2> reference_nodal_force;
      /// Bit mask of the boundary tags of a point (bit k = tag k, k < 8).
      std::vector<std::uint8_t> boundary_tags;
      /// Body index (element groups of later issues; 0 here).
      std::vector<unsigned int> group;

      std::size_t
      size() const
      {
        return X.size();
      }

      /// Resize all arrays; new entries are zero (phi: 1).
      void
      resize(const std::size_t n);

      /// Append a point with all data zero but phi = 1; returns its index.
      unsigned int
      add_point(const Point2 &x, const std::uint8_t tags = 0);

      /**
       * Keep only the points with keep[i] == true, in their order. Returns
       * the map old index -> new index (numbers::invalid_unsigned_int for
       * removed points).
       */
      std::vector<unsigned int>
      compact(const std::vector<bool> &keep);
    };

    /**
     * Calls @p visit with every array of @p cloud (a PointCloud, const or
     * not), in one fixed order, for what treats all of them alike: the
     * compaction and the restart files. A new array is added here and in
     * PointCloud::resize (with its value for new points).
     */
    template <typename Cloud, typename Visitor>
    void
    for_each_point_array(Cloud &cloud, Visitor &&visit)
    {
      visit(cloud.X);
      visit(cloud.u);
      visit(cloud.velocity);
      visit(cloud.stress_rate);
      visit(cloud.d_avg);
      visit(cloud.phi);
      visit(cloud.temperature);
      visit(cloud.reference_nodal_force);
      visit(cloud.boundary_tags);
      visit(cloud.group);
    }

    /**
     * A triangle mesh on a point cloud. Cells are counter-clockwise and in
     * canonical order (see canonicalize()), so that the same point set and
     * connectivity always give an identical mesh.
     */
    struct Mesh
    {
      std::vector<std::array<unsigned int, 3>> cells;
      /**
       * Boundary edges (edges used by exactly one cell), oriented so that the
       * body lies to their left, stored loop by loop: loop k consists of
       * boundary_edges[loop_starts[k]] ... boundary_edges[loop_starts[k+1]-1]
       * (so loop_starts has one entry more than there are loops, the last
       * one boundary_edges.size()) and each edge starts where the previous one
       * ended; the last edge of a loop ends where its first one starts. The
       * outer loop runs counter-clockwise, holes clockwise. See
       * extract_boundary() for the order of the loops and for pinch points.
       */
      std::vector<std::array<unsigned int, 2>> boundary_edges;
      std::vector<unsigned int>                loop_starts;
    };

    /// Calls @p visit with every array of @p mesh (a Mesh, const or not),
    /// in one fixed order (restart files).
    template <typename MeshType, typename Visitor>
    void
    for_each_mesh_array(MeshType &mesh, Visitor &&visit)
    {
      visit(mesh.cells);
      visit(mesh.boundary_edges);
      visit(mesh.loop_starts);
    }

    /**
     * Rotate every cell so that its smallest vertex index comes first (keeping
     * the counter-clockwise orientation; cells that are clockwise by the
     * exact orientation predicate on @p X are reversed) and sort the cells
     * lexicographically.
     */
    void
    canonicalize(Mesh &mesh, const std::vector<Point2> &X);

    /**
     * Fill mesh.boundary_edges and mesh.loop_starts from mesh.cells, which
     * must be counter-clockwise (e.g. by canonicalize()); throws if an edge
     * occurs twice in the same direction (cells that are not consistently
     * oriented, or overlap).
     *
     * Each loop starts with its lexicographically smallest edge, and the
     * loops are ordered by their first edges, so the result depends only on
     * the set of cells. At a pinch point, a vertex with several outgoing
     * boundary edges (parts of the body that touch in one vertex), the loop
     * continues after the incoming edge u -> v with the outgoing edge that
     * bounds the same fan of cells around v, i.e. the first one clockwise
     * from v -> u. Found by turning through the cells around v, this needs
     * no coordinates; parts that touch in a vertex get separate loops.
     */
    void
    extract_boundary(Mesh &mesh);

    /**
     * Remove the points of @p cloud that are in no cell of @p mesh (the
     * alpha shape left them out: they leave the body) and renumber the
     * mesh; returns whether any were removed.
     */
    bool
    remove_unused_points(PointCloud &cloud, Mesh &mesh);

    /**
     * For each cell of @p mesh the index of the cell of @p previous with the
     * same corners once the points of @p previous are renumbered by
     * @p new_index (the map of PointCloud::compact() or adapt_points(), with
     * numbers::invalid_unsigned_int for removed points; empty: the same
     * numbering), or numbers::invalid_unsigned_int for a new cell. Both
     * meshes must be canonical and the renumbering must keep the order of
     * the points (as compact() and adapt_points() do), so that mapped cells
     * stay canonical and sorted.
     */
    std::vector<unsigned int>
    previous_cell_indices(const Mesh                      &previous,
                          const std::vector<unsigned int> &new_index,
                          const Mesh                      &mesh);

    /// The number of connected parts of @p mesh (cells joined by a common
    /// point) with at least @p min_cells cells, e.g. of a body that
    /// separated.
    unsigned int
    n_connected_parts(const Mesh &mesh, const unsigned int min_cells = 1);

    /// For each cell of @p mesh a label of its connected part (cells joined
    /// by a common point): cells of one part have the same label.
    std::vector<unsigned int>
    connected_part_of_cells(const Mesh &mesh);

    /**
     * Removes the connected parts of @p mesh none of whose points lies in
     * the box @p x_range x @p y_range (infinite bounds allowed): material
     * that has left the modelled region, such as a chip that has left a
     * periodic cut-out. Re-extracts the boundary if it removed cells, and
     * returns how many it removed. The points stay in the cloud (unused).
     */
    unsigned int
    remove_parts_outside(const std::vector<Point2>   &X,
                         const std::array<double, 2> &x_range,
                         const std::array<double, 2> &y_range,
                         Mesh                        &mesh);

    /// Circumradius of the triangle (a, b, c); infinite if it is degenerate.
    double
    circumradius(const Point2 &a, const Point2 &b, const Point2 &c);

    /// Inradius of the triangle (a, b, c).
    double
    inradius(const Point2 &a, const Point2 &b, const Point2 &c);

    /**
     * d_avg of (2.54): for each point the mean distance to the points it
     * shares an edge with in @p mesh. Points of no cell get 0.
     */
    std::vector<double>
    average_neighbour_distance(const std::vector<Point2> &X, const Mesh &mesh);
  } // namespace remeshing
} // namespace surfin
