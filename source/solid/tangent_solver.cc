#include <deal.II/base/mpi.h>

#include <surfin/solid/tangent_solver.h>

#include <stdexcept>
#include <type_traits>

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
      else if (method == Method::gmres_with_amg)
        {
          if (!dealii::Utilities::MPI::job_supports_mpi())
            throw std::logic_error(
              "TangentSolver: GMRES with AMG needs MPI initialised");
          // ML's smoothed aggregation as deal.II sets it up by default
          // (Chebyshev smoother, two sweeps): a threshold of 0.02 or 0, three
          // sweeps or Gauss-Seidel changed the GMRES iterations of the 25 um
          // 3d passover by less than 7 %.
          amg = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        }
      else
        umfpack =
          std::make_unique<SparseLU>(SparseLU::Ordering::nested_dissection);
    }


    void
    TangentSolver::set_near_null_space(
      const std::vector<std::vector<bool>> &modes)
    {
      amg_data.constant_modes = modes;
      factors_valid           = false;
    }


    void
    TangentSolver::reset()
    {
      if (klu)
        klu->reset();
      factors_valid = false;
    }


    template <typename MatrixType, typename VectorType>
    bool
    TangentSolver::solve_with_preconditioner(const MatrixType  &matrix,
                                             VectorType        &x,
                                             const VectorType  &rhs,
                                             const double       tolerance,
                                             const unsigned int max_iterations)
    {
      try
        {
          if constexpr (std::is_same_v<VectorType, dealii::Vector<double>>)
            n_gmres_iterations +=
              amg ? solve_with_gmres(
                      matrix, x, rhs, *amg, max_iterations, tolerance)
                  : solve_with_gmres(
                      matrix, x, rhs, *umfpack, max_iterations, tolerance);
          else
            n_gmres_iterations +=
              solve_with_gmres(matrix, x, rhs, *amg, max_iterations, tolerance);
        }
      catch (const dealii::SolverControl::NoConvergence &)
        {
          n_gmres_iterations += max_iterations;
          return false;
        }
      // GMRES tests the residual of its own recurrence. With the factors
      // of a nearly singular earlier tangent (a body that floats before the
      // contact closes) the preconditioned solution amplifies round-off,
      // and the true residual can be far above that estimate.
      VectorType residual(rhs);
      return matrix.residual(residual, x, rhs) <= 2.0 * tolerance;
    }


    template <typename MatrixType, typename VectorType>
    void
    TangentSolver::solve_iteratively(const MatrixType &matrix,
                                     VectorType       &x,
                                     const VectorType &rhs,
                                     const double      tolerance)
    {
      if (factors_valid && max_gmres_iterations > 0 &&
          solve_with_preconditioner(
            matrix, x, rhs, tolerance, max_gmres_iterations))
        return;

      // Fresh factors (the reused UMFPACK of a serial matrix) or a fresh
      // hierarchy; valid once made.
      factors_valid = false;
      if constexpr (std::is_same_v<VectorType, dealii::Vector<double>>)
        if (umfpack)
          {
            umfpack->factorize(matrix);
            ++n_setups;
            factors_valid = true;
            umfpack->vmult(x, rhs);
            return;
          }
      amg->initialize(matrix, amg_data);
      ++n_setups;
      factors_valid = true;
      if (!solve_with_preconditioner(
            matrix, x, rhs, tolerance, fresh_budget * max_gmres_iterations))
        throw std::runtime_error(
          "GMRES with a fresh multigrid hierarchy did not reach the "
          "tolerance within " +
          std::to_string(fresh_budget * max_gmres_iterations) + " iterations");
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
          ++n_setups;
          klu->vmult(x, rhs);
        }
      else if (method == Method::umfpack)
        {
          umfpack->factorize(matrix);
          ++n_setups;
          umfpack->vmult(x, rhs);
        }
      else
        solve_iteratively(matrix, x, rhs, tolerance);
    }


    void
    TangentSolver::solve(const dealii::TrilinosWrappers::SparseMatrix &matrix,
                         dealii::TrilinosWrappers::MPI::Vector        &x,
                         const dealii::TrilinosWrappers::MPI::Vector  &rhs,
                         const double tolerance)
    {
      if (method != Method::gmres_with_amg)
        throw std::logic_error("TangentSolver: a distributed matrix is solved "
                               "by GMRES with AMG only");
      solve_iteratively(matrix, x, rhs, tolerance);
    }
  } // namespace solid
} // namespace surfin
