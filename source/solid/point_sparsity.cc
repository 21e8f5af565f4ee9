#include <surfin/base/key_groups.h>
#include <surfin/solid/point_sparsity.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <algorithm>
#include <stdexcept>

namespace surfin
{
  namespace solid
  {
    template <std::size_t max_components>
    void
    make_point_sparsity_pattern(
      const std::vector<std::array<unsigned int, 3>> &cells,
      const std::vector<std::array<dealii::types::global_dof_index,
                                   max_components>>  &point_dofs,
      const unsigned int                              n_components,
      const dealii::types::global_dof_index           n_dofs,
      const dealii::AffineConstraints<double>        &constraints,
      dealii::SparsityPattern                        &pattern)
    {
      using dealii::types::global_dof_index;
      // Constraints that couple unknowns (periodic sides) add the couplings
      // of the unknowns they depend on: deal.II's general path.
      if (std::any_of(constraints.get_lines().begin(),
                      constraints.get_lines().end(),
                      [](const auto &line) { return !line.entries.empty(); }))
        {
          dealii::DynamicSparsityPattern dsp(n_dofs);
          std::vector<global_dof_index>  dofs;
          for (const auto &cell : cells)
            {
              dofs.clear();
              for (const unsigned int p : cell)
                for (unsigned int c = 0; c < n_components; ++c)
                  dofs.push_back(point_dofs[p][c]);
              constraints.add_entries_local_to_global(dofs, dsp, false);
            }
          pattern.copy_from(dsp);
          return;
        }

      // The points each point shares a cell with, itself included (with
      // repetitions).
      const std::size_t n_points = point_dofs.size();
      auto neighbours            = base::group_by_key(n_points, [&](auto emit) {
        for (const auto &cell : cells)
          for (const unsigned int p : cell)
            for (const unsigned int q : cell)
              emit(p, q);
      });

      std::vector<std::vector<global_dof_index>> rows(n_dofs);
      for (std::size_t p = 0; p < n_points; ++p)
        {
          if (neighbours.start[p] == neighbours.start[p + 1])
            continue;
          const auto first = neighbours.items.begin() + neighbours.start[p];
          auto       last  = neighbours.items.begin() + neighbours.start[p + 1];
          std::sort(first, last);
          last = std::unique(first, last);

          std::vector<global_dof_index> columns;
          for (auto q = first; q != last; ++q)
            for (unsigned int c = 0; c < n_components; ++c)
              if (!constraints.is_constrained(point_dofs[*q][c]))
                columns.push_back(point_dofs[*q][c]);
          for (unsigned int c = 0; c < n_components; ++c)
            {
              const global_dof_index row = point_dofs[p][c];
              if (constraints.is_constrained(row))
                rows[row] = {row};
              else
                rows[row] = columns;
            }
        }
      // Sorts each row, the diagonal first.
      pattern.copy_from(n_dofs, n_dofs, rows.begin(), rows.end());
    }


    template void
    make_point_sparsity_pattern<3>(
      const std::vector<std::array<unsigned int, 3>> &,
      const std::vector<std::array<dealii::types::global_dof_index, 3>> &,
      const unsigned int,
      const dealii::types::global_dof_index,
      const dealii::AffineConstraints<double> &,
      dealii::SparsityPattern &);
    template void
    make_point_sparsity_pattern<4>(
      const std::vector<std::array<unsigned int, 3>> &,
      const std::vector<std::array<dealii::types::global_dof_index, 4>> &,
      const unsigned int,
      const dealii::types::global_dof_index,
      const dealii::AffineConstraints<double> &,
      dealii::SparsityPattern &);


    std::vector<unsigned int>
    cell_entry_positions(
      const dealii::SparsityPattern                      &pattern,
      const std::vector<dealii::types::global_dof_index> &cell_dof_indices,
      const unsigned int                                  dofs_per_cell,
      const std::vector<bool>                            &included)
    {
      constexpr unsigned int invalid = dealii::numbers::invalid_unsigned_int;
      if (pattern.n_nonzero_elements() >= invalid)
        throw std::invalid_argument(
          "cell_entry_positions: too many matrix entries for 32 bits");
      const std::size_t         n_cells = included.size();
      const unsigned int        n_rows  = pattern.n_rows();
      std::vector<unsigned int> positions(n_cells * dofs_per_cell *
                                            dofs_per_cell,
                                          invalid);

      // The rows k * dofs_per_cell + i of the included cells, by their dof.
      const auto cell_rows = base::group_by_key(n_rows, [&](auto emit) {
        for (std::size_t k = 0; k < n_cells; ++k)
          if (included[k])
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              emit(cell_dof_indices[k * dofs_per_cell + i],
                   k * dofs_per_cell + i);
      });

      std::vector<unsigned int> position_of_column(pattern.n_cols(), invalid);
      for (unsigned int row = 0; row < n_rows; ++row)
        {
          for (auto entry = pattern.begin(row); entry != pattern.end(row);
               ++entry)
            position_of_column[entry->column()] = entry->global_index();
          for (unsigned int r = cell_rows.start[row];
               r < cell_rows.start[row + 1];
               ++r)
            {
              const unsigned int cell_row = cell_rows.items[r];
              const auto         dofs     = cell_dof_indices.begin() +
                                cell_row / dofs_per_cell * dofs_per_cell;
              auto position =
                positions.begin() + std::size_t(cell_row) * dofs_per_cell;
              for (unsigned int j = 0; j < dofs_per_cell; ++j, ++position)
                {
                  *position = position_of_column[dofs[j]];
                  if (*position == invalid)
                    throw std::invalid_argument(
                      "cell_entry_positions: a coupling of a cell is not in "
                      "the sparsity pattern");
                }
            }
          for (auto entry = pattern.begin(row); entry != pattern.end(row);
               ++entry)
            position_of_column[entry->column()] = invalid;
        }
      return positions;
    }
  } // namespace solid
} // namespace surfin
