// The contact mesh of section 4.3.4 between two blocks with non-matching
// grids (10 x 10 cells below, 11 x 11 above, as in a contact patch test):
// with the blocks touching, every interface edge of both blocks is the base
// side of a contact triangle (no holes) whose opposite node is on the other
// block; the same with the upper block pressed 1 % of an element into the
// lower one (the first shrinkage, 1/100 of the element height on each side,
// still separates the boundaries) and 5 % (the shrinkage doubles until the
// CDT succeeds); with the blocks apart by 0.6 (alpha = 6 keeps triangles
// across gaps of a few elements: they are inactive) and by 3 (none). Also
// counted: contact triangles off the interface (none: the facing-surfaces
// filter drops the flat ones between the blocks' sides, which are in line).
// Both size measures of the reverse alpha test: the thesis' circumradius leaves
// holes in the closed contact, the distance from the base side does not.
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/contact_mesh.h>

#include "remeshing_test_tools.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

using namespace surfin::remeshing;

namespace
{
  using remeshing_tests::add_block;


  void
  report(const std::string           &title,
         const double                 shift_y,
         const double                 shift_x,
         const ContactMeshParameters &parameters)
  {
    std::vector<Point2>       X;
    std::vector<unsigned int> body;
    Mesh                      mesh;
    add_block(X, body, mesh, 0.0, 0.0, 1.0, 10, 0);
    add_block(X, body, mesh, shift_x, 1.0 - shift_y, 1.0, 11, 1);
    canonicalize(mesh, X);
    extract_boundary(mesh);

    const ContactMesh contact =
      generate_contact_mesh(X, mesh, body, parameters);
    // Interface edges (both ends on y = 1 - shift_y of their block's line)
    // that are a base side, per body, and the other contact cells.
    const auto on_interface = [&](const unsigned int p) {
      const double line = body[p] == 0 ? 1.0 : 1.0 - shift_y;
      return std::abs(X[p][1] - line) < 1e-12;
    };
    unsigned int n_interface[2] = {0, 0}, n_covered[2] = {0, 0};
    for (const auto &edge : mesh.boundary_edges)
      if (on_interface(edge[0]) && on_interface(edge[1]))
        {
          const unsigned int b = body[edge[0]];
          ++n_interface[b];
          n_covered[b] += std::any_of(contact.cells.begin(),
                                      contact.cells.end(),
                                      [&](const ContactCell &cell) {
                                        return cell.nodes[0] == edge[0] &&
                                               cell.nodes[1] == edge[1];
                                      });
        }
    unsigned int n_other = 0;
    bool         valid   = true;
    for (const auto &cell : contact.cells)
      {
        const unsigned int b = body[cell.nodes[0]];
        valid = valid && body[cell.nodes[1]] == b && body[cell.nodes[2]] != b;
        const auto &bulk = mesh.cells[cell.base_cell];
        valid            = valid &&
                std::count(bulk.begin(), bulk.end(), cell.nodes[0]) == 1 &&
                std::count(bulk.begin(), bulk.end(), cell.nodes[1]) == 1;
        if (!(on_interface(cell.nodes[0]) && on_interface(cell.nodes[1])))
          ++n_other;
      }
    std::cout << title << ": interface edges that are a base side "
              << n_covered[0] << " of " << n_interface[0] << " below, "
              << n_covered[1] << " of " << n_interface[1] << " above; "
              << n_other << " other contact cells; shrinkage factor "
              << contact.shrinkage
              << "; opposite nodes on the other block, bases edges of their "
                 "cells: "
              << (valid ? "yes" : "no") << std::endl;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(6);
  ContactMeshParameters parameters;
  for (const auto measure :
       {ContactSizeMeasure::base_distance, ContactSizeMeasure::circumradius})
    {
      parameters.size_measure = measure;
      std::cout << (measure == ContactSizeMeasure::circumradius
                      ? "size measure circumradius (thesis)"
                      : "size measure base distance (default)")
                << std::endl;
      report("touching", 0.0, 0.0, parameters);
      report("penetrating by 1 % of an element", 0.001, 0.0, parameters);
      report("penetrating by 5 % of an element", 0.005, 0.0, parameters);
      report("apart by 0.6", -0.6, 0.0, parameters);
      report("apart by 3", -3.0, 0.0, parameters);
    }
}
