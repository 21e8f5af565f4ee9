#ifndef surfin_solid_tangent_solver_h
#define surfin_solid_tangent_solver_h

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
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
    template <typename MatrixType, typename VectorType, typename Preconditioner>
    unsigned int
    solve_with_gmres(const MatrixType     &matrix,
                     VectorType           &x,
                     const VectorType     &rhs,
                     const Preconditioner &preconditioner,
                     const unsigned int    max_iterations,
                     const double          tolerance)
    {
      dealii::SolverControl control(max_iterations, tolerance, false, false);
      dealii::SolverGMRES<VectorType> gmres(
        control,
        typename dealii::SolverGMRES<VectorType>::AdditionalData(
          max_iterations + 2, true));
      x.reinit(rhs);
      gmres.solve(matrix, x, rhs, preconditioner);
      return control.last_step();
    }


    /**
     * The linear solves of a Newton iteration on one sparsity pattern, by
     * one of four methods:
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
     *   change;
     * - GMRES preconditioned by algebraic multigrid (Trilinos ML, smoothed
     *   aggregation with the near null space set by set_near_null_space()),
     *   its hierarchy built from an earlier tangent and rebuilt on the same
     *   terms as the factors above. Its cost grows about linearly with the
     *   unknowns, a 3d factorisation's much faster: at 49k unknowns a
     *   hierarchy costs 0.35 s and a GMRES iteration 10 ms. Needs MPI
     * initialised (Epetra).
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
        gmres_with_reused_umfpack,
        gmres_with_amg
      };

      /// @p max_gmres_iterations: the budget of GMRES before it refactorises
      /// or rebuilds the multigrid hierarchy (used by the GMRES methods only).
      TangentSolver(const Method       method,
                    const unsigned int max_gmres_iterations);

      /**
       * Solve @p matrix @p x = @p rhs. The direct methods solve exactly (up
       * to round-off); GMRES stops once |rhs - matrix x| <= @p tolerance.
       * Throws std::runtime_error if a factorisation finds the matrix
       * singular, or GMRES with a fresh multigrid hierarchy misses the
       * tolerance.
       */
      void
      solve(const dealii::SparseMatrix<double> &matrix,
            dealii::Vector<double>             &x,
            const dealii::Vector<double>       &rhs,
            const double                        tolerance);

      /// The same for a matrix and vectors distributed over MPI processes
      /// (collective); GMRES with AMG only.
      void
      solve(const dealii::TrilinosWrappers::SparseMatrix &matrix,
            dealii::TrilinosWrappers::MPI::Vector        &x,
            const dealii::TrilinosWrappers::MPI::Vector  &rhs,
            const double                                  tolerance);

      /// The near null space of the matrices for multigrid: per mode, which
      /// unknowns it moves. For a periodic cut-out these are the
      /// translations (dealii::DoFTools::extract_constant_modes()); rotations
      /// are not, periodicity forbids them (adding them measurably slowed
      /// GMRES).
      void
      set_near_null_space(const std::vector<std::vector<bool>> &modes);

      /// Forget the factors (and KLU's pivots): the next solve factorises
      /// afresh.
      void
      reset();

      /// Counts since construction: factorisations (or multigrid hierarchies
      /// built), and GMRES iterations.
      unsigned int n_setups = 0, n_gmres_iterations = 0;

    private:
      /// GMRES on @p matrix with the current factors or hierarchy as the
      /// preconditioner; whether it met @p tolerance (true residual) within
      /// @p max_iterations.
      template <typename MatrixType, typename VectorType>
      bool
      solve_with_preconditioner(const MatrixType  &matrix,
                                VectorType        &x,
                                const VectorType  &rhs,
                                const double       tolerance,
                                const unsigned int max_iterations);

      /// The GMRES methods: GMRES with the factors or hierarchy of an
      /// earlier matrix where they still serve, else with fresh ones.
      template <typename MatrixType, typename VectorType>
      void
      solve_iteratively(const MatrixType &matrix,
                        VectorType       &x,
                        const VectorType &rhs,
                        const double      tolerance);

      /// A fresh multigrid hierarchy may take this many times the budget of
      /// a reused one before the solve counts as failed: the budget bounds
      /// the cost of an outdated hierarchy, not that of a fresh one.
      static constexpr unsigned int fresh_budget = 10;

      const Method       method;
      const unsigned int max_gmres_iterations;
      /// The LU or multigrid object of the method (the others stay empty).
      std::unique_ptr<RefactoringLU>                             klu;
      std::unique_ptr<SparseLU>                                  umfpack;
      std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> amg;
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData  amg_data;
      /// Whether umfpack or amg holds factors of an earlier matrix of the
      /// pattern that the next solve may reuse.
      bool factors_valid = false;
    };

  } // namespace solid
} // namespace surfin

#endif
