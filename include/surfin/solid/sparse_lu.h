#ifndef surfin_solid_sparse_lu_h
#define surfin_solid_sparse_lu_h

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/solid/sorted_rows.h>

#include <istream>
#include <ostream>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * Sparse LU factorisation of the Newton tangent with UMFPACK, used as a
     * direct solver and as the preconditioner of GMRES.
     *
     * Compared with deal.II's SparseDirectUMFPACK it
     * - keeps the symbolic analysis and the index arrays as long as the
     *   sparsity pattern does not change (a PFEM step without a connectivity
     *   change keeps its pattern). The analysis sees the pattern only (no
     *   values), so a reused one is the one a fresh analysis would give, and
     *   a run resumed from a restart file factorises bit for bit as the
     *   uninterrupted one;
     * - solves without UMFPACK's iterative refinement: the Newton iteration
     *   and GMRES correct the residual themselves, and refinement costs a
     *   matrix product and another pair of triangular solves per solve;
     * - uses UMFPACK's symmetric strategy: a fill-reducing ordering of
     *   A + A^T, diagonal pivots preferred (still threshold-checked).
     */
    class SparseLU
    {
    public:
      /// How the unknowns are ordered before the factorisation.
      enum class Ordering
      {
        /// Approximate minimum degree (AMD): the cheaper analysis, and the
        /// lesser fill-in for 2d meshes.
        minimum_degree,
        /// METIS' nested dissection: for 3d meshes half the flops of AMD
        /// (measured on a 49k-unknown hexahedral elasticity tangent: 1.2e11
        /// against 2.5e11, the factorisation 2.5 times faster).
        nested_dissection
      };

      explicit SparseLU(const Ordering ordering = Ordering::minimum_degree);
      ~SparseLU();
      SparseLU(const SparseLU &) = delete;
      SparseLU &
      operator=(const SparseLU &) = delete;

      /// Factorise @p matrix; throws std::runtime_error if it is singular.
      void
      factorize(const dealii::SparseMatrix<double> &matrix);

      /// dst = A^-1 src with the last factorisation.
      void
      vmult(dealii::Vector<double>       &dst,
            const dealii::Vector<double> &src) const;

      /**
       * Write the matrix of the last factorisation as UMFPACK took it (the
       * sorted CSR arrays and the pattern they came from), so that read()
       * can compute the same factors again: a restart file that keeps the
       * solver history of a run.
       */
      void
      write(std::ostream &out) const;

      /// Read what write() wrote and factorise it: the factors are bit for
      /// bit those of the written object, the analysis seeing the pattern
      /// only.
      void
      read(std::istream &in);

    private:
      /// Whether the index arrays describe the pattern of @p matrix.
      bool
      same_pattern(const dealii::SparseMatrix<double> &matrix) const;
      /// The index arrays of the pattern of @p matrix, then analyse_arrays().
      void
      analyse(const dealii::SparseMatrix<double> &matrix);
      /// UMFPACK's symbolic analysis of the index arrays.
      void
      analyse_arrays();
      /// UMFPACK's numeric factorisation of the arrays.
      void
      factorize_arrays();
      void
      free_numeric();
      void
      free_symbolic();

      /// The matrix as UMFPACK reads it: as the compressed columns of A^T
      /// (it then solves with A^T transposed).
      SortedRows<long> rows;

      Ordering                    ordering;
      void                       *symbolic = nullptr;
      void                       *numeric  = nullptr;
      std::vector<double>         control;
      mutable std::vector<long>   work_index;
      mutable std::vector<double> work;
    };


    /**
     * Preconditioner from the LU factors of an earlier matrix M, corrected
     * on a patch P of unknowns by an exact solve with the present matrix A
     * (a multiplicative Schwarz step):
     *   z = M^-1 r,   z_P += A_PP^-1 (r - A z)_P,
     * so that the preconditioned residual r - A z vanishes on P.
     *
     * A remesh that changes cells changes the tangent there by O(1), while
     * everywhere else it drifts slowly with the deformation; old factors
     * then precondition well except near the changed cells, where GMRES
     * stalls until the whole tangent is factorised again. With P the
     * unknowns of the changed cells and their neighbours, the correction
     * costs a factorisation of the small block A_PP, and a matrix product
     * and a pair of small triangular solves per application.
     */
    class PatchCorrectedLU
    {
    public:
      /// @p factors and @p matrix are kept by reference. @p patch lists
      /// distinct unknowns; an empty patch gives the plain factors.
      PatchCorrectedLU(
        const SparseLU                                     &factors,
        const dealii::SparseMatrix<double>                 &matrix,
        const std::vector<dealii::types::global_dof_index> &patch);

      void
      vmult(dealii::Vector<double>       &dst,
            const dealii::Vector<double> &src) const;

    private:
      const SparseLU                              &factors;
      const dealii::SparseMatrix<double>          &matrix;
      std::vector<dealii::types::global_dof_index> patch;
      dealii::SparsityPattern                      block_pattern;
      dealii::SparseMatrix<double>                 block;
      SparseLU                                     block_factors;
      mutable dealii::Vector<double>               residual;
      mutable dealii::Vector<double>               block_residual;
      mutable dealii::Vector<double>               block_correction;
    };
  } // namespace solid
} // namespace surfin

#endif
