// The m x m grid of unknowns of the sparse solver tests: the pattern of the
// five-point stencil and its off-diagonal entries with upwinded convection.
#pragma once

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_pattern.h>

namespace five_point_grid
{
  constexpr unsigned int m = 20;

  /// Calls @p entry(row, column, value) for the off-diagonal entries of
  /// every row: -1 - @p convection towards the lower neighbours in i and j,
  /// -1 towards the upper ones.
  template <typename Entry>
  void
  for_each_off_diagonal(const double convection, const Entry &entry)
  {
    for (unsigned int i = 0; i < m; ++i)
      for (unsigned int j = 0; j < m; ++j)
        {
          const unsigned int row = i * m + j;
          if (i > 0)
            entry(row, row - m, -1.0 - convection);
          if (i + 1 < m)
            entry(row, row + m, -1.0);
          if (j > 0)
            entry(row, row - 1, -1.0 - convection);
          if (j + 1 < m)
            entry(row, row + 1, -1.0);
        }
  }

  /// The pattern: the diagonal and the off-diagonals above.
  inline void
  make_pattern(dealii::SparsityPattern &pattern)
  {
    dealii::DynamicSparsityPattern dsp(m * m);
    for (unsigned int row = 0; row < m * m; ++row)
      dsp.add(row, row);
    for_each_off_diagonal(0.0,
                          [&](const unsigned int row,
                              const unsigned int column,
                              double) { dsp.add(row, column); });
    pattern.copy_from(dsp);
  }
} // namespace five_point_grid
