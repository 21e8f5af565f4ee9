#include <deal.II/base/exceptions.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <surfin/base/binary_io.h>
#include <surfin/solid/sparse_lu.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <umfpack.h>

namespace surfin
{
  namespace solid
  {
    SparseLU::SparseLU(const Ordering ordering)
        : ordering(ordering)
    {
    }


    SparseLU::~SparseLU()
    {
      free_numeric();
      free_symbolic();
    }


    void
    SparseLU::free_numeric()
    {
      if (numeric != nullptr)
        umfpack_dl_free_numeric(&numeric);
      numeric = nullptr;
    }


    void
    SparseLU::free_symbolic()
    {
      if (symbolic != nullptr)
        umfpack_dl_free_symbolic(&symbolic);
      symbolic = nullptr;
    }


    bool
    SparseLU::same_pattern(const dealii::SparseMatrix<double> &matrix) const
    {
      return symbolic != nullptr &&
             rows.describes(matrix.get_sparsity_pattern());
    }


    void
    SparseLU::analyse(const dealii::SparseMatrix<double> &matrix)
    {
      free_numeric();
      free_symbolic();
      rows.build(matrix.get_sparsity_pattern());
      analyse_arrays();
    }


    void
    SparseLU::analyse_arrays()
    {
      const long n = static_cast<long>(rows.row_start.size()) - 1;
      control.resize(UMFPACK_CONTROL);
      umfpack_dl_defaults(control.data());
      control[UMFPACK_IRSTEP] = 0;
      // The tangents have a symmetric pattern and are symmetric or nearly
      // so: an ordering of A + A^T with diagonal pivots (still
      // threshold-checked) fills in and searches less than the unsymmetric
      // strategy (measured 15 % less solve time on the 32x32 P1P1 block).
      control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
      control[UMFPACK_ORDERING] = ordering == Ordering::nested_dissection
                                    ? UMFPACK_ORDERING_METIS
                                    : UMFPACK_ORDERING_AMD;
      // Pattern only (no values): see the class documentation.
      const long status = umfpack_dl_symbolic(n,
                                              n,
                                              rows.row_start.data(),
                                              rows.column.data(),
                                              nullptr,
                                              &symbolic,
                                              control.data(),
                                              nullptr);
      if (status != UMFPACK_OK)
        {
          free_symbolic();
          throw std::runtime_error("UMFPACK's symbolic analysis failed "
                                   "(status " +
                                   std::to_string(status) + ")");
        }
      work_index.resize(n);
      work.resize(n);
    }


    void
    SparseLU::factorize(const dealii::SparseMatrix<double> &matrix)
    {
      if (!same_pattern(matrix))
        analyse(matrix);
      rows.copy_values(matrix);
      factorize_arrays();
    }


    void
    SparseLU::factorize_arrays()
    {
      free_numeric();
      const long status = umfpack_dl_numeric(rows.row_start.data(),
                                             rows.column.data(),
                                             rows.value.data(),
                                             symbolic,
                                             &numeric,
                                             control.data(),
                                             nullptr);
      if (status != UMFPACK_OK)
        {
          free_numeric();
          throw std::runtime_error(
            status == UMFPACK_WARNING_singular_matrix
              ? "the matrix is singular"
              : "UMFPACK's factorisation failed (status " +
                  std::to_string(status) + ")");
        }
    }


    void
    SparseLU::write(std::ostream &out) const
    {
      Assert(numeric != nullptr, dealii::ExcMessage("Nothing factorised."));
      base::write_binary(out, rows.row_start);
      base::write_binary(out, rows.column);
      base::write_binary(out, rows.sorted_position);
      base::write_binary(out, rows.value);
      base::write_binary(out, rows.pattern_columns);
    }


    void
    SparseLU::read(std::istream &in)
    {
      free_numeric();
      free_symbolic();
      base::read_binary(in, rows.row_start);
      base::read_binary(in, rows.column);
      base::read_binary(in, rows.sorted_position);
      base::read_binary(in, rows.value);
      base::read_binary(in, rows.pattern_columns);
      if (!in || rows.row_start.empty() ||
          rows.column.size() != rows.value.size())
        throw std::runtime_error("the stored LU factorisation is truncated");
      analyse_arrays();
      factorize_arrays();
    }


    void
    SparseLU::vmult(dealii::Vector<double>       &dst,
                    const dealii::Vector<double> &src) const
    {
      Assert(numeric != nullptr, dealii::ExcMessage("Nothing factorised."));
      AssertDimension(src.size(), work.size());
      dst.reinit(src.size(), true);
      // The factors are those of A^T (the CSR arrays read as columns), so
      // A x = b is the transposed solve.
      const long status = umfpack_dl_wsolve(UMFPACK_At,
                                            rows.row_start.data(),
                                            rows.column.data(),
                                            rows.value.data(),
                                            dst.data(),
                                            src.data(),
                                            numeric,
                                            control.data(),
                                            nullptr,
                                            work_index.data(),
                                            work.data());
      AssertThrow(status == UMFPACK_OK,
                  dealii::ExcMessage("UMFPACK's solve failed (status " +
                                     std::to_string(status) + ")"));
    }


    PatchCorrectedLU::PatchCorrectedLU(
      const SparseLU                                     &factors,
      const dealii::SparseMatrix<double>                 &matrix,
      const std::vector<dealii::types::global_dof_index> &patch)
        : factors(factors)
        , matrix(matrix)
        , patch(patch)
    {
      if (patch.empty())
        return;
      const unsigned int        invalid = dealii::numbers::invalid_unsigned_int;
      std::vector<unsigned int> local(matrix.m(), invalid);
      for (unsigned int i = 0; i < patch.size(); ++i)
        {
          Assert(local[patch[i]] == invalid,
                 dealii::ExcMessage("The patch lists an unknown twice."));
          local[patch[i]] = i;
        }
      dealii::DynamicSparsityPattern pattern(patch.size());
      for (unsigned int i = 0; i < patch.size(); ++i)
        for (auto entry = matrix.begin(patch[i]); entry != matrix.end(patch[i]);
             ++entry)
          if (local[entry->column()] != invalid)
            pattern.add(i, local[entry->column()]);
      block_pattern.copy_from(pattern);
      block.reinit(block_pattern);
      for (unsigned int i = 0; i < patch.size(); ++i)
        for (auto entry = matrix.begin(patch[i]); entry != matrix.end(patch[i]);
             ++entry)
          if (local[entry->column()] != invalid)
            block.set(i, local[entry->column()], entry->value());
      block_factors.factorize(block);
      block_residual.reinit(patch.size());
      block_correction.reinit(patch.size());
    }


    void
    PatchCorrectedLU::vmult(dealii::Vector<double>       &dst,
                            const dealii::Vector<double> &src) const
    {
      factors.vmult(dst, src);
      if (patch.empty())
        return;
      residual.reinit(src.size(), true);
      matrix.residual(residual, dst, src);
      for (unsigned int i = 0; i < patch.size(); ++i)
        block_residual[i] = residual[patch[i]];
      block_factors.vmult(block_correction, block_residual);
      for (unsigned int i = 0; i < patch.size(); ++i)
        dst[patch[i]] += block_correction[i];
    }
  } // namespace solid
} // namespace surfin
