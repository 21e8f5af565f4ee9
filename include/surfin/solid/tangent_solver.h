#ifndef surfin_solid_tangent_solver_h
#define surfin_solid_tangent_solver_h

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/solid/refactoring_lu.h>
#include <surfin/solid/sparse_lu.h>

#include <memory>

namespace surfin
{
  namespace solid
  {
    /**
     * Solve @p matrix @p x = @p rhs by GMRES from x = 0, right-preconditioned
     * by @p preconditioner and without restart, until GMRES' estimate of the
     * residual |rhs - matrix x| (in the units of @p tolerance) is below
     * @p tolerance. Returns the iterations; throws
     * dealii::SolverControl::NoConvergence after @p max_iterations. The
     * estimate is that of the recurrence, exact only in exact arithmetic:
     * with a nearly singular preconditioner it can be far below the true
     * residual (see TangentSolver).
     */
    template <typename Preconditioner>
    unsigned int
    solve_with_gmres(const dealii::SparseMatrix<double> &matrix,
                     dealii::Vector<double>             &x,
                     const dealii::Vector<double>       &rhs,
                     const Preconditioner               &preconditioner,
                     const unsigned int                  max_iterations,
                     const double                        tolerance)
    {
      dealii::SolverControl control(max_iterations, tolerance, false, false);
      dealii::SolverGMRES<dealii::Vector<double>> gmres(
        control,
        dealii::SolverGMRES<dealii::Vector<double>>::AdditionalData(
          max_iterations + 2, true));
      x.reinit(rhs.size());
      gmres.solve(matrix, x, rhs, preconditioner);
      return control.last_step();
    }


    /**
     * The linear solves of a Newton iteration on one sparsity pattern, by
     * one of three methods:
     * - KLU, reusing the pivots of the first factorisation (RefactoringLU):
     *   the fastest for small 2d systems;
     * - UMFPACK, factorised afresh at every solve (SparseLU);
     * - GMRES preconditioned by the UMFPACK factors of an earlier tangent,
     *   refactorised only when GMRES does not reach the tolerance within its
     *   iteration budget or its answer's true residual exceeds twice the
     *   tolerance. For 3d systems a factorisation costs some fifty
     *   preconditioner applications (49k unknowns: 3.5 s against 0.07 s),
     *   and the tangents of successive Newton iterations and increments
     *   differ little where the contact set and the plastic zone do not
     *   change.
     *
     * What is factorised depends only on the matrices since the last
     * reset(): a caller that must repeat itself bit for bit from a restart
     * resets where the restart begins.
     */
    class TangentSolver
    {
    public:
      enum class Method
      {
        klu,
        umfpack,
        gmres_with_reused_umfpack
      };

      /// @p max_gmres_iterations: the budget of GMRES before it refactorises
      /// (used by Method::gmres_with_reused_umfpack only).
      TangentSolver(const Method       method,
                    const unsigned int max_gmres_iterations);

      /**
       * Solve @p matrix @p x = @p rhs. The direct methods solve exactly (up
       * to round-off); GMRES stops once |rhs - matrix x| <= @p tolerance.
       * Throws std::runtime_error if a factorisation finds the matrix
       * singular.
       */
      void
      solve(const dealii::SparseMatrix<double> &matrix,
            dealii::Vector<double>             &x,
            const dealii::Vector<double>       &rhs,
            const double                        tolerance);

      /// Forget the factors (and KLU's pivots): the next solve factorises
      /// afresh.
      void
      reset();

      /// Counts since construction: factorisations, and GMRES iterations of
      /// the solves with reused factors.
      unsigned int n_factorisations = 0, n_gmres_iterations = 0;

    private:
      const Method       method;
      const unsigned int max_gmres_iterations;
      /// The LU objects of the method (the other stays empty).
      std::unique_ptr<RefactoringLU> klu;
      std::unique_ptr<SparseLU>      umfpack;
      /// Whether umfpack holds factors of an earlier matrix of the pattern
      /// that the next solve may reuse.
      bool                   factors_valid = false;
      dealii::Vector<double> residual;
    };
  } // namespace solid
} // namespace surfin

#endif
