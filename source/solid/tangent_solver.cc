#include <surfin/solid/tangent_solver.h>

namespace surfin
{
  namespace solid
  {
    TangentSolver::TangentSolver(const Method       method,
                                 const unsigned int max_gmres_iterations)
        : method(method)
        , max_gmres_iterations(max_gmres_iterations)
    {
      if (method == Method::klu)
        klu = std::make_unique<RefactoringLU>();
      else
        umfpack =
          std::make_unique<SparseLU>(SparseLU::Ordering::nested_dissection);
    }


    void
    TangentSolver::reset()
    {
      if (klu)
        klu->reset();
      factors_valid = false;
    }


    void
    TangentSolver::solve(const dealii::SparseMatrix<double> &matrix,
                         dealii::Vector<double>             &x,
                         const dealii::Vector<double>       &rhs,
                         const double                        tolerance)
    {
      if (method == Method::klu)
        {
          klu->factorize(matrix);
          ++n_factorisations;
          klu->vmult(x, rhs);
          return;
        }
      if (method == Method::gmres_with_reused_umfpack && factors_valid &&
          max_gmres_iterations > 0)
        {
          try
            {
              n_gmres_iterations += solve_with_gmres(
                matrix, x, rhs, *umfpack, max_gmres_iterations, tolerance);
              // GMRES tests the residual of its own recurrence. With the
              // factors of a nearly singular earlier tangent (a body that
              // floats before the contact closes) the preconditioned
              // solution amplifies round-off, and the true residual can be
              // far above that estimate: then factorise afresh.
              residual.reinit(rhs.size(), true);
              if (matrix.residual(residual, x, rhs) <= 2.0 * tolerance)
                return;
            }
          catch (const dealii::SolverControl::NoConvergence &)
            {
              n_gmres_iterations += max_gmres_iterations;
            }
        }
      factors_valid = false;
      umfpack->factorize(matrix);
      ++n_factorisations;
      factors_valid = true;
      umfpack->vmult(x, rhs);
    }
  } // namespace solid
} // namespace surfin
