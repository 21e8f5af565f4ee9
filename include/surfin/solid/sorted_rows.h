#ifndef surfin_solid_sorted_rows_h
#define surfin_solid_sorted_rows_h

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <algorithm>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * The CSR arrays of a deal.II sparse matrix with the entries of each row
     * sorted by column, as the sparse direct solvers (UMFPACK, KLU) read
     * them: as the compressed columns of the transpose. deal.II stores the
     * diagonal first, so entry k of the matrix (in its storage order) is
     * value[sorted_position[k]]. @p Index is the solver's index type.
     */
    template <typename Index>
    struct SortedRows
    {
      std::vector<Index>       row_start;
      std::vector<Index>       column;
      std::vector<std::size_t> sorted_position;
      std::vector<double>      value;
      /// The pattern's columns in deal.II's order, to recognise it.
      std::vector<unsigned int> pattern_columns;

      /// Whether the arrays describe @p pattern.
      bool
      describes(const dealii::SparsityPattern &pattern) const
      {
        if (pattern.n_rows() + 1 != row_start.size() ||
            pattern.n_nonzero_elements() != pattern_columns.size())
          return false;
        std::size_t k = 0;
        for (unsigned int row = 0; row < pattern.n_rows(); ++row)
          for (unsigned int j = 0; j < pattern.row_length(row); ++j, ++k)
            if (pattern.column_number(row, j) != pattern_columns[k])
              return false;
        return true;
      }

      /// The index arrays of @p pattern (values zero).
      void
      build(const dealii::SparsityPattern &pattern)
      {
        const unsigned int n = pattern.n_rows();
        AssertDimension(n, pattern.n_cols());
        const std::size_t nnz = pattern.n_nonzero_elements();
        row_start.assign(n + 1, 0);
        column.resize(nnz);
        sorted_position.resize(nnz);
        pattern_columns.resize(nnz);
        value.assign(nnz, 0.0);
        std::vector<std::size_t> source_entry(nnz);
        std::size_t              k = 0;
        for (unsigned int row = 0; row < n; ++row)
          {
            const std::size_t first = k;
            for (unsigned int j = 0; j < pattern.row_length(row); ++j, ++k)
              {
                pattern_columns[k] = pattern.column_number(row, j);
                source_entry[k]    = k;
              }
            std::sort(source_entry.begin() + first,
                      source_entry.begin() + k,
                      [&](const std::size_t a, const std::size_t b) {
                        return pattern_columns[a] < pattern_columns[b];
                      });
            for (std::size_t i = first; i < k; ++i)
              {
                column[i] = pattern_columns[source_entry[i]];
                sorted_position[source_entry[i]] = i;
              }
            row_start[row + 1] = k;
          }
      }

      /// The values of @p matrix, whose pattern the arrays describe.
      void
      copy_values(const dealii::SparseMatrix<double> &matrix)
      {
        std::size_t k = 0;
        for (const auto &entry : matrix)
          value[sorted_position[k++]] = entry.value();
      }
    };
  } // namespace solid
} // namespace surfin

#endif
