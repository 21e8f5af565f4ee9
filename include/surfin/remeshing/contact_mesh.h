#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <vector>

namespace surfin
{
  namespace remeshing
  {
    /// What the reverse alpha test of the contact mesh measures.
    enum class ContactSizeMeasure
    {
      /// The circumradius, as (2.53) and the thesis.
      circumradius,
      /// The distance of the opposite node from the base side.
      base_distance
    };

    /// The contact mesh generation of section 4.3.4.
    struct ContactMeshParameters
    {
      ContactSizeMeasure size_measure = ContactSizeMeasure::base_distance;
      /// alpha of the reverse alpha test; the thesis: 6, so that the
      /// contact patches have no voids.
      double alpha = 6.0;
      /// The first shrinkage depth as a fraction of the local element
      /// height (the thesis: 1/100), doubled until the CDT succeeds.
      double initial_shrinkage = 0.01;
      /// How often the shrinkage is doubled before the generation fails.
      unsigned int max_doublings = 8;
      /// Whether a base side and its opposite node may belong to the same
      /// body (self-contact, section 4.3.5).
      bool self_contact = false;

      /// Declares "alpha", "size measure", "initial shrinkage", "maximum
      /// doublings" and "self contact" in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * A triangle of the contact domain: the base side a -> b is a boundary
     * edge of the bulk mesh, oriented as the boundary (its body on the
     * left), and c is the opposite node on the other body.
     */
    struct ContactCell
    {
      std::array<unsigned int, 3> nodes;
      /// The bulk cell that has the base side as an edge.
      unsigned int base_cell;
    };

    struct ContactMesh
    {
      std::vector<ContactCell> cells;
      /// The shrinkage depth factor that gave a valid CDT.
      double shrinkage = 0.0;
      /// l_char^glob of (4.49).
      double characteristic_length = 0.0;
    };

    /// The contact mesh generation failed after the last doubling of the
    /// shrinkage.
    class ContactMeshFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * The first point of @p X (by index) that lies strictly inside a cell of
     * @p mesh of another body than its own (@p body per point), or
     * numbers::invalid_unsigned_int if the bodies do not overlap. Points on
     * a cell's edges or corners (touching bodies) do not count.
     */
    unsigned int
    first_point_inside_other_body(const std::vector<Point2>       &X,
                                  const Mesh                      &mesh,
                                  const std::vector<unsigned int> &body);

    /**
     * The contact domain mesh between the bodies of @p bulk (section 4.3.4,
     * figure 4.21), whose points @p X belong to the bodies @p body:
     * 1. the boundary points move inwards along their vertex normals by
     *    s h (h the height of the smallest adjacent bulk cell over its
     *    boundary edge, s the shrinkage factor);
     * 2. a constrained Delaunay triangulation of the shrunk boundary points
     *    with the boundary edges as constraints; where constraints cross or
     *    an edge is split by a point, s doubles and the CDT is repeated;
     * 3. the filters: a candidate needs exactly one boundary edge (its base
     *    side) and its third node on the outer side of it, by the mean of
     *    the two vertex normals; its third node must be on another body
     *    (or on the same one with self-contact), and (added to the
     *    thesis' filters) its vertex normal must point against the base
     *    side's normal: the surfaces face each other, which drops the flat
     *    triangles between sides in line (symmetry edges, block corners);
     * 4. the reverse alpha test: a candidate is dropped where its size
     *    exceeds alpha l_char^glob, l_char^glob = (2 l_ave + l_min) / 3
     *    (4.49) of the candidates' base sides (their other edges span the
     *    gap: with them l_char grows with the gap and the test keeps
     *    triangles across any gap), all in the shrunk placements. The
     *    size is the circumradius as in (2.53), or the distance of the
     *    opposite node from the base side (the default: the flat triangles
     *    of a closed contact have a circumradius of about L^2 / (8 gap),
     *    with a shrunk gap of 2 s h, and fail the circumradius test at
     *    s = 1/100, so that the contact mesh has holes).
     * The cells are used on the real placements (step 5 of figure 4.21),
     * ordered by base side. Throws ContactMeshFailure when no shrinkage up
     * to the last doubling gives a valid CDT.
     */
    ContactMesh
    generate_contact_mesh(const std::vector<Point2>       &X,
                          const Mesh                      &bulk,
                          const std::vector<unsigned int> &body,
                          const ContactMeshParameters     &parameters);

    /**
     * The boundary points of a bulk mesh with their vertex normals (the mean
     * of the adjacent boundary edges' outward normals, normalised) and the
     * smallest height of the adjacent boundary cells over their boundary
     * edge: what the contact mesh shrinks the boundary by (4.3.4) and the
     * self-contact treatment moves its candidates by (4.3.5).
     */
    struct BoundaryPointFrames
    {
      std::vector<unsigned int> points;
      std::vector<Vector2>      normal;
      std::vector<double>       height;
    };

    BoundaryPointFrames
    boundary_point_frames(const std::vector<Point2> &X, const Mesh &bulk);

    /**
     * Self-contact (section 4.3.5): the displacements of the points for the
     * next bulk CDT. The candidates are the nodes of the contact cells of
     * @p contact (the contact mesh of the last step, on the bulk mesh
     * @p bulk at the placements @p X) whose three nodes belong to one body;
     * each moves by @p fraction (the thesis: 5 %) of its element height
     * against its vertex normal. A closed self-contact (a separated chip on
     * its base, both in one body) would otherwise give the CDT of the body
     * zero-thickness cells or crossing boundary edges. The moved placements
     * serve the CDT and the alpha shape only; the cells are used on the
     * real placements. Zero for every other point.
     */
    std::vector<Vector2>
    self_contact_offsets(const std::vector<Point2>       &X,
                         const Mesh                      &bulk,
                         const ContactMesh               &contact,
                         const std::vector<unsigned int> &body,
                         const double                     fraction = 0.05);
  } // namespace remeshing
} // namespace surfin
