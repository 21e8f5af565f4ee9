// RefactoringLU (KLU, pivots reused between factorisations of one pattern):
// - a nonsymmetric convection-diffusion matrix on a 20 x 20 grid is solved to
//   round-off, and so are the same matrix with its values drifted by a few
//   per cent (as Newton tangents drift), which reuses the pivots;
// - when the drift makes the reused pivots unfit (the diagonal, where the
//   first factorisation pivoted, nearly vanishes while the off-diagonals
//   grow), the pivots are chosen afresh and the solve is still exact;
// - reset() makes the next factorisation choose its pivots afresh; the
//   solution is then the same as without the reset to round-off;
// - a singular matrix is an exception, not an abort.
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/solid/refactoring_lu.h>

#include "five_point_grid.h"

#include <cmath>
#include <iostream>
#include <stdexcept>

using namespace dealii;
using surfin::solid::RefactoringLU;

namespace
{
  using five_point_grid::m;

  /// Five-point stencil: diagonal @p diagonal, upwinded convection of
  /// strength @p convection, each entry scaled by 1 + drift sin(...).
  void
  fill(SparseMatrix<double> &A,
       const double          diagonal,
       const double          convection,
       const double          drift)
  {
    A = 0;
    auto scaled =
      [&](const unsigned int row, const unsigned int col, const double value) {
        A.set(row, col, value * (1.0 + drift * std::sin(row + 3.0 * col)));
      };
    for (unsigned int row = 0; row < m * m; ++row)
      scaled(row, row, diagonal);
    five_point_grid::for_each_off_diagonal(convection, scaled);
  }

  /// Nearly the permutation that swaps the unknowns (i, 2k) and (i, 2k+1):
  /// well conditioned, but with a diagonal of 1e-9.
  void
  fill_swapped(SparseMatrix<double> &A)
  {
    A = 0;
    for (unsigned int row = 0; row < m * m; ++row)
      {
        const unsigned int partner = row % 2 == 0 ? row + 1 : row - 1;
        for (auto entry = A.begin(row); entry != A.end(row); ++entry)
          entry->value() = entry->column() == row       ? 1e-9
                           : entry->column() == partner ? 1.0
                                                        : 0.01;
      }
  }

  double
  solve_error(const RefactoringLU &lu, const SparseMatrix<double> &A)
  {
    Vector<double> x(m * m), b(m * m), y(m * m);
    for (unsigned int k = 0; k < x.size(); ++k)
      x[k] = std::cos(0.37 * k);
    A.vmult(b, x);
    lu.vmult(y, b);
    y -= x;
    return y.linfty_norm() / x.linfty_norm();
  }
} // namespace

int
main()
{
  SparsityPattern pattern;
  five_point_grid::make_pattern(pattern);
  SparseMatrix<double> A(pattern);
  RefactoringLU        lu;

  fill(A, 4.5, 0.5, 0.0);
  lu.factorize(A);
  std::cout << "first matrix: error < 1e-12: "
            << (solve_error(lu, A) < 1e-12 ? "yes" : "no") << ", fresh "
            << lu.n_fresh << ", reused " << lu.n_reused << std::endl;

  for (const double drift : {0.01, 0.03, 0.05})
    {
      fill(A, 4.5, 0.5, drift);
      lu.factorize(A);
      std::cout << "drift " << drift << ": error < 1e-12: "
                << (solve_error(lu, A) < 1e-12 ? "yes" : "no") << ", fresh "
                << lu.n_fresh << ", reused " << lu.n_reused << std::endl;
    }

  // A vanishing diagonal: the first factorisation's diagonal pivots would
  // grow without bound.
  fill_swapped(A);
  lu.factorize(A);
  std::cout << "vanishing diagonal: error < 1e-12: "
            << (solve_error(lu, A) < 1e-12 ? "yes" : "no") << ", fresh "
            << lu.n_fresh << ", reused " << lu.n_reused << std::endl;

  fill(A, 4.5, 0.5, 0.02);
  lu.factorize(A);
  Vector<double> b(m * m), reused(m * m), fresh(m * m);
  for (unsigned int k = 0; k < b.size(); ++k)
    b[k] = 1.0 + k % 7;
  lu.vmult(reused, b);
  lu.reset();
  lu.factorize(A);
  lu.vmult(fresh, b);
  fresh -= reused;
  std::cout << "after reset: fresh " << lu.n_fresh << ", reused " << lu.n_reused
            << ", same solution to 1e-12: "
            << (fresh.linfty_norm() < 1e-12 * reused.linfty_norm() ? "yes"
                                                                   : "no")
            << std::endl;

  // A zero row.
  fill(A, 4.5, 0.5, 0.0);
  for (auto entry = A.begin(5); entry != A.end(5); ++entry)
    entry->value() = 0.0;
  try
    {
      lu.reset();
      lu.factorize(A);
      std::cout << "singular matrix: no exception" << std::endl;
    }
  catch (const std::runtime_error &e)
    {
      std::cout << "singular matrix: " << e.what() << std::endl;
    }
}
