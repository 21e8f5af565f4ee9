// Self-contact (section 4.3.5): a separated piece of a body pressed back onto
// the body's rest. One body made of two blocks (10 x 10 cells below, 11 x 11
// above, the upper one first 1 % of an element above the lower one, so that
// the contact mesh of that step, with self-contact, spans the gap); then the
// upper block moves down by 3 % of an element, 2 % into the lower one, as a
// penalty-like closed contact leaves it. The next bulk CDT of the body with
// its previous boundary as constraints:
// - on the real placements the upper block's bottom edges cross the lower
//   block's top (the CDT fails, or makes cells that join the blocks);
// - with the candidates of the last contact mesh moved inwards by 5 % of
//   their element height (self_contact_offsets()), the CDT succeeds and
//   every cell lies in one block: the 200 + 242 cells of the blocks.
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/contact_mesh.h>

#include "remeshing_test_tools.h"

#include <algorithm>
#include <iostream>

using namespace surfin::remeshing;

namespace
{
  /// The CDT and alpha shape of the body with the previous boundary as
  /// constraints, on @p placements: the number of cells and of cells with
  /// points of both blocks (points from @p first_upper on are the upper
  /// block's), or the error.
  void
  remesh(const std::string                              &title,
         const std::vector<Point2>                      &placements,
         const std::vector<unsigned int>                &body,
         const std::vector<std::array<unsigned int, 2>> &boundary,
         const unsigned int                              first_upper)
  {
    AlphaShapeParameters alpha;
    alpha.alpha  = 1.2;
    alpha.l_char = 0.1;
    try
      {
        const Mesh mesh = generate_body_meshes(placements,
                                               body,
                                               boundary,
                                               alpha,
                                               {},
                                               MeshRegion::inside_constraints);
        std::cout << title << ": " << mesh.cells.size() << " cells, "
                  << remeshing_tests::n_cells_joining(mesh, first_upper)
                  << " of them join the blocks" << std::endl;
      }
    catch (const std::exception &)
      {
        std::cout << title << ": the CDT fails" << std::endl;
      }
  }
} // namespace

int
main()
{
  std::vector<Point2>       X;
  std::vector<unsigned int> body;
  Mesh                      mesh;
  const unsigned int        first_upper =
    remeshing_tests::two_blocks_of_one_body(X, body, mesh);

  ContactMeshParameters parameters;
  parameters.self_contact   = true;
  const ContactMesh contact = generate_contact_mesh(X, mesh, body, parameters);
  const auto        self    = std::count_if(contact.cells.begin(),
                                  contact.cells.end(),
                                  [&](const ContactCell &cell) {
                                    return (cell.nodes[0] >= first_upper) !=
                                           (cell.nodes[2] >= first_upper);
                                  });
  std::cout << "contact mesh 1 % apart: " << contact.cells.size() << " cells, "
            << self << " of them between the blocks" << std::endl;

  // The next step: the upper block 2 % of an element into the lower one.
  for (unsigned int p = first_upper; p < X.size(); ++p)
    X[p][1] -= 0.003;
  remesh("real placements", X, body, mesh.boundary_edges, first_upper);

  const std::vector<Vector2> offsets =
    self_contact_offsets(X, mesh, contact, body);
  std::vector<Point2> moved   = X;
  unsigned int        n_moved = 0;
  for (unsigned int p = 0; p < X.size(); ++p)
    {
      moved[p] += offsets[p];
      n_moved += offsets[p].norm() > 0.0 ? 1 : 0;
    }
  std::cout << "self-contact candidates moved: " << n_moved
            << " (the 11 + 12 points of the two facing edges)" << std::endl;
  remesh("candidates moved by 5 % of their element height",
         moved,
         body,
         mesh.boundary_edges,
         first_upper);
}
