#pragma once

#include <deal.II/base/types.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <array>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * The sparsity pattern of unknowns that live at points only (TRI3,
     * P1P1): point p carries unknowns point_dofs[p][0 ... n_components-1]
     * (invalid where p is in no cell), and two unknowns couple where their
     * points share one of @p cells. Rows of constrained unknowns hold only
     * their diagonal, and no row holds a constrained column: the pattern
     * DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false)
     * gives for such elements, built directly from the cells instead of
     * through a DynamicSparsityPattern. Where a constraint couples
     * unknowns (periodic sides), the pattern is built through
     * AffineConstraints::add_entries_local_to_global() instead.
     * Instantiated for arrays of 3 and 4 unknowns per point.
     */
    template <std::size_t max_components>
    void
    make_point_sparsity_pattern(
      const std::vector<std::array<unsigned int, 3>> &cells,
      const std::vector<std::array<dealii::types::global_dof_index,
                                   max_components>>  &point_dofs,
      const unsigned int                              n_components,
      const dealii::types::global_dof_index           n_dofs,
      const dealii::AffineConstraints<double>        &constraints,
      dealii::SparsityPattern                        &pattern);

    /**
     * Where the cell matrices go in a matrix of @p pattern: for each cell k
     * with included[k], the global entry indices (positions in the matrix's
     * value array) of its couplings (i, j), i, j < @p dofs_per_cell, at
     * [(k * dofs_per_cell + i) * dofs_per_cell + j], for cell dofs
     * cell_dof_indices[k * dofs_per_cell + i]; invalid_unsigned_int for the
     * other cells. Built row by row from a table of the row's entries by
     * column, which costs a fraction of a search in the pattern per entry.
     * Throws std::invalid_argument if a coupling of an included cell is not
     * in the pattern or the pattern has more entries than 32 bits count.
     */
    std::vector<unsigned int>
    cell_entry_positions(
      const dealii::SparsityPattern                      &pattern,
      const std::vector<dealii::types::global_dof_index> &cell_dof_indices,
      const unsigned int                                  dofs_per_cell,
      const std::vector<bool>                            &included);
  } // namespace solid
} // namespace surfin
