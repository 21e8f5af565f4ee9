#ifndef surfin_solid_refactoring_lu_h
#define surfin_solid_refactoring_lu_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/solid/sorted_rows.h>

#include <memory>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * Sparse LU factorisation (KLU) for a sequence of matrices of one
     * pattern whose values change smoothly, as the Newton tangents of a
     * small problem: the first factorisation chooses its pivots; the next
     * ones reuse them (KLU's refactorisation, no pivot search) as long as
     * the pivot growth stays within a factor of 100 of that of the last
     * fresh factorisation, and choose them afresh otherwise.
     *
     * For the 2d wear cut-out (500-900 unknowns) the refactorisation takes
     * half to three quarters of the time of a fresh UMFPACK factorisation
     * (SparseLU); for 3d systems, where the fill-in dominates, SparseLU's
     * supernodal kernels are several times faster.
     *
     * The factors depend on the matrices since the last reset(): a caller
     * that must repeat itself bit for bit from a restart resets where the
     * restart begins.
     */
    class RefactoringLU
    {
    public:
      RefactoringLU();
      ~RefactoringLU();
      RefactoringLU(const RefactoringLU &) = delete;
      RefactoringLU &
      operator=(const RefactoringLU &) = delete;

      /// Factorise @p matrix; throws std::runtime_error if it is singular.
      void
      factorize(const dealii::SparseMatrix<double> &matrix);

      /// dst = A^-1 src with the last factorisation.
      void
      vmult(dealii::Vector<double>       &dst,
            const dealii::Vector<double> &src) const;

      /// The next factorisation chooses its pivots afresh.
      void
      reset();

      /// Factorisations since construction that chose their pivots afresh
      /// and that reused them.
      unsigned int n_fresh = 0, n_reused = 0;

    private:
      /// Whether the arrays describe the pattern of @p matrix.
      bool
      same_pattern(const dealii::SparseMatrix<double> &matrix) const;
      void
      analyse(const dealii::SparseMatrix<double> &matrix);
      void
      factorize_fresh();

      /// KLU's objects (klu.h stays out of this header).
      struct KLU;
      std::unique_ptr<KLU> klu;
      /// The reciprocal pivot growth of the last fresh factorisation.
      double fresh_growth = 0.0;
      /// The matrix as KLU reads it: as the compressed columns of A^T,
      /// which it factorises; vmult() solves with the transpose of that.
      SortedRows<int> rows;
    };
  } // namespace solid
} // namespace surfin

#endif
