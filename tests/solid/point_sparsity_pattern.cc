// make_point_sparsity_pattern() builds the sparsity pattern of point-only
// unknowns directly from the cells. It must be exactly the pattern of
// DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false),
// which the solver used before, for TRI3 (2 components) and P1P1 (3), with
// fixed values on parts of the boundary, and with constraints that couple
// unknowns (periodic side edges).
//
// cell_entry_positions() must give, for every cell without constrained
// dofs, the global entry index SparsityPattern::operator() finds for each
// coupling, and invalid for the other cells; a cell whose couplings the
// pattern lacks is refused.
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <surfin/solid/point_sparsity.h>

#include <algorithm>
#include <iostream>

using namespace dealii;

namespace
{
  bool
  same_pattern(const SparsityPattern &a, const SparsityPattern &b)
  {
    if (a.n_rows() != b.n_rows() ||
        a.n_nonzero_elements() != b.n_nonzero_elements())
      return false;
    for (unsigned int row = 0; row < a.n_rows(); ++row)
      {
        if (a.row_length(row) != b.row_length(row))
          return false;
        for (unsigned int k = 0; k < a.row_length(row); ++k)
          if (a.column_number(row, k) != b.column_number(row, k))
            return false;
      }
    return true;
  }


  void
  check(const unsigned int n_components)
  {
    Triangulation<2> triangulation;
    GridGenerator::subdivided_hyper_cube_with_simplices(triangulation, 4);
    const FESystem<2> fe(FE_SimplexP<2>(1), n_components);
    DoFHandler<2>     dof_handler(triangulation);
    dof_handler.distribute_dofs(fe);

    std::vector<std::array<unsigned int, 3>>            cells;
    std::vector<std::array<types::global_dof_index, 3>> point_dofs(
      triangulation.n_vertices(),
      {{numbers::invalid_dof_index,
        numbers::invalid_dof_index,
        numbers::invalid_dof_index}});
    AffineConstraints<double> constraints;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        std::array<unsigned int, 3> points;
        for (unsigned int v = 0; v < 3; ++v)
          {
            points[v] = cell->vertex_index(v);
            for (unsigned int c = 0; c < n_components; ++c)
              point_dofs[points[v]][c] = cell->vertex_dof_index(v, c);
            // u_x = 0 on the left edge, u = 0 on the bottom, as in the
            // rubber blocks.
            const Point<2> &x = cell->vertex(v);
            for (unsigned int c = 0; c < 2; ++c)
              if ((x[0] == 0. && c == 0) || x[1] == 0.)
                if (!constraints.is_constrained(cell->vertex_dof_index(v, c)))
                  {
                    constraints.add_line(cell->vertex_dof_index(v, c));
                    constraints.set_inhomogeneity(cell->vertex_dof_index(v, c),
                                                  0.1);
                  }
          }
        cells.push_back(points);
      }
    constraints.close();

    DynamicSparsityPattern dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    SparsityPattern reference;
    reference.copy_from(dsp);

    SparsityPattern direct;
    surfin::solid::make_point_sparsity_pattern(cells,
                                               point_dofs,
                                               n_components,
                                               dof_handler.n_dofs(),
                                               constraints,
                                               direct);
    std::cout << n_components << " components: " << dof_handler.n_dofs()
              << " unknowns, " << constraints.n_constraints() << " fixed, "
              << reference.n_nonzero_elements()
              << " entries; same as DoFTools: "
              << (same_pattern(direct, reference) ? "yes" : "no") << std::endl;

    const unsigned int                   n = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> cell_dofs;
    std::vector<bool>                    unconstrained;
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(dofs);
        cell_dofs.insert(cell_dofs.end(), dofs.begin(), dofs.end());
        unconstrained.push_back(
          std::none_of(dofs.begin(), dofs.end(), [&](const auto dof) {
            return constraints.is_constrained(dof);
          }));
      }
    const auto positions =
      surfin::solid::cell_entry_positions(direct, cell_dofs, n, unconstrained);
    unsigned int n_included = 0, n_wrong = 0;
    for (std::size_t k = 0; k < unconstrained.size(); ++k)
      {
        n_included += unconstrained[k];
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            {
              const unsigned int expected =
                unconstrained[k]
                  ? direct(cell_dofs[k * n + i], cell_dofs[k * n + j])
                  : numbers::invalid_unsigned_int;
              n_wrong += positions[(k * n + i) * n + j] != expected;
            }
      }
    std::cout << "  cell entry positions of " << n_included << " of "
              << unconstrained.size()
              << " cells (those without fixed dofs), wrong: " << n_wrong
              << std::endl;
    try
      {
        surfin::solid::cell_entry_positions(
          direct, cell_dofs, n, std::vector<bool>(unconstrained.size(), true));
        std::cout << "  a cell with couplings outside the pattern was accepted"
                  << std::endl;
      }
    catch (const std::invalid_argument &error)
      {
        std::cout << "  " << error.what() << std::endl;
      }

    // Periodic sides: u on the right edge tied to u on the left edge at the
    // same height; the pattern gains the couplings through the ties.
    AffineConstraints<double> periodic;
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (unsigned int v = 0; v < 3; ++v)
        if (cell->vertex(v)[0] == 1.0 && cell->vertex(v)[1] > 0.0)
          for (const auto &other : dof_handler.active_cell_iterators())
            for (unsigned int w = 0; w < 3; ++w)
              if (other->vertex(w)[0] == 0.0 &&
                  other->vertex(w)[1] == cell->vertex(v)[1])
                for (unsigned int c = 0; c < n_components; ++c)
                  {
                    const auto right = cell->vertex_dof_index(v, c);
                    if (!periodic.is_constrained(right))
                      {
                        periodic.add_line(right);
                        periodic.add_entry(right,
                                           other->vertex_dof_index(w, c),
                                           1.0);
                      }
                  }
    periodic.close();
    DynamicSparsityPattern periodic_dsp(dof_handler.n_dofs());
    DoFTools::make_sparsity_pattern(dof_handler, periodic_dsp, periodic, false);
    SparsityPattern periodic_reference, periodic_direct;
    periodic_reference.copy_from(periodic_dsp);
    surfin::solid::make_point_sparsity_pattern(cells,
                                               point_dofs,
                                               n_components,
                                               dof_handler.n_dofs(),
                                               periodic,
                                               periodic_direct);
    std::cout << "  periodic sides: " << periodic.n_constraints()
              << " tied unknowns, " << periodic_reference.n_nonzero_elements()
              << " entries; same as DoFTools: "
              << (same_pattern(periodic_direct, periodic_reference) ? "yes"
                                                                    : "no")
              << std::endl;
  }
} // namespace


int
main()
{
  check(2);
  check(3);
  return 0;
}
