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
     * through a DynamicSparsityPattern. Every constraint must fix a value
     * (couple no unknowns); throws std::invalid_argument otherwise.
     */
    void
    make_point_sparsity_pattern(
      const std::vector<std::array<unsigned int, 3>> &cells,
      const std::vector<std::array<dealii::types::global_dof_index, 3>>
                                              &point_dofs,
      const unsigned int                       n_components,
      const dealii::types::global_dof_index    n_dofs,
      const dealii::AffineConstraints<double> &constraints,
      dealii::SparsityPattern                 &pattern);
  } // namespace solid
} // namespace surfin
