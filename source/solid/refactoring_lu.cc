#include <deal.II/base/exceptions.h>

#include <surfin/solid/refactoring_lu.h>

#include <algorithm>
#include <klu.h>
#include <stdexcept>

namespace surfin
{
  namespace solid
  {
    struct RefactoringLU::KLU
    {
      klu_common    common;
      klu_symbolic *symbolic = nullptr;
      klu_numeric  *numeric  = nullptr;

      KLU()
      {
        klu_defaults(&common);
      }
      ~KLU()
      {
        free_numeric();
        free_symbolic();
      }
      void
      free_numeric()
      {
        if (numeric != nullptr)
          klu_free_numeric(&numeric, &common);
        numeric = nullptr;
      }
      void
      free_symbolic()
      {
        if (symbolic != nullptr)
          klu_free_symbolic(&symbolic, &common);
        symbolic = nullptr;
      }
    };


    RefactoringLU::RefactoringLU()
        : klu(std::make_unique<KLU>())
    {
    }


    RefactoringLU::~RefactoringLU() = default;


    void
    RefactoringLU::reset()
    {
      klu->free_numeric();
    }


    bool
    RefactoringLU::same_pattern(
      const dealii::SparseMatrix<double> &matrix) const
    {
      return klu->symbolic != nullptr &&
             rows.describes(matrix.get_sparsity_pattern());
    }


    void
    RefactoringLU::analyse(const dealii::SparseMatrix<double> &matrix)
    {
      klu->free_numeric();
      klu->free_symbolic();
      rows.build(matrix.get_sparsity_pattern());
      klu->symbolic = klu_analyze(rows.row_start.size() - 1,
                                  rows.row_start.data(),
                                  rows.column.data(),
                                  &klu->common);
      if (klu->symbolic == nullptr)
        throw std::runtime_error("KLU: the analysis of the matrix failed");
    }


    void
    RefactoringLU::factorize_fresh()
    {
      klu->free_numeric();
      klu->numeric = klu_factor(rows.row_start.data(),
                                rows.column.data(),
                                rows.value.data(),
                                klu->symbolic,
                                &klu->common);
      if (klu->numeric == nullptr || klu->common.status == KLU_SINGULAR)
        {
          klu->free_numeric();
          throw std::runtime_error("KLU: the matrix is singular");
        }
      klu_rgrowth(rows.row_start.data(),
                  rows.column.data(),
                  rows.value.data(),
                  klu->symbolic,
                  klu->numeric,
                  &klu->common);
      fresh_growth = klu->common.rgrowth;
      ++n_fresh;
    }


    void
    RefactoringLU::factorize(const dealii::SparseMatrix<double> &matrix)
    {
      if (!same_pattern(matrix))
        analyse(matrix);
      // The values of a row are stored in the pattern's order; KLU takes
      // them sorted by column.
      rows.copy_values(matrix);
      if (klu->numeric != nullptr)
        {
          // Reuse the pivots unless the growth of the refactorisation says
          // they no longer fit these values.
          if (klu_refactor(rows.row_start.data(),
                           rows.column.data(),
                           rows.value.data(),
                           klu->symbolic,
                           klu->numeric,
                           &klu->common) &&
              klu_rgrowth(rows.row_start.data(),
                          rows.column.data(),
                          rows.value.data(),
                          klu->symbolic,
                          klu->numeric,
                          &klu->common) &&
              klu->common.rgrowth > 1e-2 * fresh_growth)
            {
              ++n_reused;
              return;
            }
        }
      factorize_fresh();
    }


    void
    RefactoringLU::vmult(dealii::Vector<double>       &dst,
                         const dealii::Vector<double> &src) const
    {
      Assert(klu->numeric != nullptr, dealii::ExcNotInitialized());
      dst = src;
      // KLU holds the factors of the transpose (the CSR rows as columns).
      klu_tsolve(
        klu->symbolic, klu->numeric, dst.size(), 1, dst.data(), &klu->common);
    }
  } // namespace solid
} // namespace surfin
