// TangentSolver, the linear solves of a Newton iteration, on the nonsymmetric
// convection-diffusion matrix of a 20 x 20 grid whose values drift by a few
// per cent from solve to solve (as Newton tangents drift):
// - KLU and UMFPACK solve every matrix to round-off, factorising each time;
// - GMRES with reused UMFPACK factors factorises only the first matrix and
//   solves the drifted ones to the requested tolerance with the old factors;
// - when the matrix has changed too much for the old factors (the
//   convection reversed), GMRES exceeds its budget and the solver factorises
//   afresh, and the solution is exact again;
// - factors of a singular matrix (the Laplacian with zero row sums, its
//   null space the constants, factorised as if regular by round-off)
//   followed by a regular one: GMRES' own residual estimate meets the
//   tolerance after 10 iterations while the true residual |b - A x| is
//   0.03 |b| (measured outside this test); the solver sees that and
//   factorises afresh, so the answer meets the tolerance;
// - reset() makes the next solve factorise;
// - a singular matrix is an exception, for every method.
// GMRES with AMG (Trilinos ML, the constants as the near null space) solves
// the drifted matrices with the hierarchy of the first, builds a fresh one
// when the reversed convection exceeds the budget, meets the tolerance each
// time, and reports a failed solve as an exception.
#include <deal.II/base/mpi.h>

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/solid/tangent_solver.h>

#include "five_point_grid.h"

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

using namespace dealii;
using surfin::solid::TangentSolver;

namespace
{
  using five_point_grid::m;

  /// The five-point stencil with upwinded convection of strength
  /// @p convection, the diagonal the negative sum of the off-diagonals plus
  /// @p shift, each entry scaled by 1 + drift sin(...).
  void
  fill(SparseMatrix<double> &A,
       const double          shift,
       const double          convection,
       const double          drift)
  {
    A = 0;
    for (unsigned int row = 0; row < m * m; ++row)
      A.set(row, row, shift);
    five_point_grid::for_each_off_diagonal(
      convection,
      [&](const unsigned int row, const unsigned int col, const double value) {
        const double entry = value * (1.0 + drift * std::sin(row + 3.0 * col));
        A.set(row, col, entry);
        A.add(row, row, -entry);
      });
  }

  /// |b - A x| / |b| for the solver's answer to A x = b.
  double
  relative_residual(TangentSolver              &solver,
                    const SparseMatrix<double> &A,
                    const double                relative_tolerance)
  {
    Vector<double> b(m * m), x(m * m), r(m * m);
    for (unsigned int k = 0; k < b.size(); ++k)
      b[k] = std::cos(0.37 * k);
    solver.solve(A, x, b, relative_tolerance * b.l2_norm());
    return A.residual(r, x, b) / b.l2_norm();
  }

  std::string
  below(const double value, const double bound)
  {
    return value <= bound ? "yes" : "no";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  SparsityPattern                  pattern;
  five_point_grid::make_pattern(pattern);
  SparseMatrix<double> A(pattern);
  const double         tolerance = 1e-10;

  const std::pair<TangentSolver::Method, std::string> methods[] = {
    {TangentSolver::Method::klu, "KLU"},
    {TangentSolver::Method::umfpack, "UMFPACK"},
    {TangentSolver::Method::gmres_with_reused_umfpack,
     "GMRES with reused UMFPACK"}};
  for (const auto &[method, name] : methods)
    {
      TangentSolver solver(method, 20);
      std::cout << name << std::endl;
      for (const double drift : {0.0, 0.01, 0.03, 0.05})
        {
          fill(A, 0.5, 0.5, drift);
          const double r = relative_residual(solver, A, tolerance);
          std::cout << "  drift " << drift
                    << ": residual below the tolerance: " << below(r, tolerance)
                    << ", factorisations " << solver.n_setups
                    << ", GMRES iterations > 0: "
                    << (solver.n_gmres_iterations > 0 ? "yes" : "no")
                    << std::endl;
        }

      // Convection reversed: the old factors are unfit.
      fill(A, 0.5, -0.9, 0.0);
      const unsigned int before = solver.n_setups;
      const double       r      = relative_residual(solver, A, tolerance);
      std::cout << "  convection reversed: residual to round-off: "
                << below(r, 1e-12) << ", factorised afresh: "
                << (solver.n_setups > before ? "yes" : "no") << std::endl;

      // Factors of a nearly singular matrix, then a regular one.
      solver.reset();
      fill(A, 0.0, 0.0, 0.0);
      relative_residual(solver, A, tolerance);
      fill(A, 1e-3, 0.0, 0.02);
      std::cout << "  after nearly singular factors: residual below the "
                   "tolerance: "
                << below(relative_residual(solver, A, tolerance), tolerance)
                << std::endl;

      solver.reset();
      const unsigned int before_reset = solver.n_setups;
      relative_residual(solver, A, tolerance);
      std::cout << "  reset: the next solve factorises: "
                << (solver.n_setups == before_reset + 1 ? "yes" : "no")
                << std::endl;

      // A zero row.
      fill(A, 0.5, 0.5, 0.0);
      for (auto entry = A.begin(5); entry != A.end(5); ++entry)
        entry->value() = 0.0;
      solver.reset();
      try
        {
          relative_residual(solver, A, tolerance);
          std::cout << "  singular matrix: no exception" << std::endl;
        }
      catch (const std::runtime_error &e)
        {
          std::cout << "  singular matrix: " << e.what() << std::endl;
        }
    }

  TangentSolver amg(TangentSolver::Method::gmres_with_amg, 40);
  amg.set_near_null_space({std::vector<bool>(m * m, true)});
  std::cout << "GMRES with AMG" << std::endl;
  for (const double drift : {0.0, 0.01, 0.03, 0.05})
    {
      fill(A, 0.5, 0.5, drift);
      const double r = relative_residual(amg, A, tolerance);
      std::cout << "  drift " << drift
                << ": residual below the tolerance: " << below(r, tolerance)
                << ", hierarchies built " << amg.n_setups << std::endl;
    }
  fill(A, 0.5, -0.9, 0.0);
  std::cout << "  convection reversed: residual below the tolerance: "
            << below(relative_residual(amg, A, tolerance), tolerance)
            << ", hierarchies built " << amg.n_setups << std::endl;
  amg.reset();
  const unsigned int before_reset = amg.n_setups;
  relative_residual(amg, A, tolerance);
  std::cout << "  reset: the next solve builds a hierarchy: "
            << (amg.n_setups == before_reset + 1 ? "yes" : "no") << std::endl;
  // A tolerance no solver meets: a fresh hierarchy's failure is an
  // exception, not a wrong answer.
  try
    {
      relative_residual(amg, A, 1e-30);
      std::cout << "  unreachable tolerance: no exception" << std::endl;
    }
  catch (const std::runtime_error &e)
    {
      std::cout << "  unreachable tolerance: " << e.what() << std::endl;
    }
}
