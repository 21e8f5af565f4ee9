// PatchCorrectedLU: the LU factors of an earlier matrix M, corrected on a
// patch P by an exact solve with the present matrix A.
// - With an empty patch it is M^-1, bit for bit.
// - The preconditioned residual r - A z vanishes on P (to round-off), which
//   is what the correction is built to do.
// - Where A differs from M by O(1) in a small region (as after a remesh that
//   changed cells there) and by a small drift everywhere else, GMRES
//   preconditioned with the corrected factors needs fewer iterations than
//   with the plain old ones, and no more than with M = A outside the region.
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/solid/sparse_lu.h>

#include <cmath>
#include <cstring>
#include <iostream>

using namespace dealii;
using surfin::solid::PatchCorrectedLU;
using surfin::solid::SparseLU;

namespace
{
  constexpr unsigned int m = 20; // grid of m x m unknowns

  unsigned int
  index(const unsigned int i, const unsigned int j)
  {
    return i * m + j;
  }

  bool
  in_region(const unsigned int i, const unsigned int j)
  {
    return i >= 8 && i <= 10 && j >= 5 && j <= 7;
  }

  /// A 5-point convection-diffusion matrix (not symmetric). @p changed
  /// alters the couplings inside the region by O(1); @p drift scales the
  /// diagonal everywhere.
  void
  fill(SparseMatrix<double> &A, const bool changed, const double drift)
  {
    A = 0;
    for (unsigned int i = 0; i < m; ++i)
      for (unsigned int j = 0; j < m; ++j)
        {
          const unsigned int row   = index(i, j);
          const double       local = changed && in_region(i, j) ? 0.2 : 1.0;
          A.set(row,
                row,
                (4.0 + (changed && in_region(i, j) ? 3.0 : 0.0)) *
                  (1.0 + drift));
          if (i > 0)
            A.set(row, index(i - 1, j), -1.2 * local);
          if (i + 1 < m)
            A.set(row, index(i + 1, j), -0.8 * local);
          if (j > 0)
            A.set(row, index(i, j - 1), -1.1 * local);
          if (j + 1 < m)
            A.set(row, index(i, j + 1), -0.9 * local);
        }
  }

  template <typename Preconditioner>
  unsigned int
  gmres_iterations(const SparseMatrix<double> &A,
                   const Vector<double>       &b,
                   const Preconditioner       &preconditioner)
  {
    SolverControl               control(200, 1e-10 * b.l2_norm(), false, false);
    SolverGMRES<Vector<double>> gmres(
      control, SolverGMRES<Vector<double>>::AdditionalData(202, true));
    Vector<double> x(b.size());
    gmres.solve(A, x, b, preconditioner);
    return control.last_step();
  }
} // namespace

int
main()
{
  const unsigned int     n = m * m;
  DynamicSparsityPattern dsp(n, n);
  for (unsigned int i = 0; i < m; ++i)
    for (unsigned int j = 0; j < m; ++j)
      {
        const unsigned int row = index(i, j);
        dsp.add(row, row);
        if (i > 0)
          dsp.add(row, index(i - 1, j));
        if (i + 1 < m)
          dsp.add(row, index(i + 1, j));
        if (j > 0)
          dsp.add(row, index(i, j - 1));
        if (j + 1 < m)
          dsp.add(row, index(i, j + 1));
      }
  SparsityPattern pattern;
  pattern.copy_from(dsp);
  SparseMatrix<double> A(pattern), M(pattern), M_drift_only(pattern);
  fill(M, false, 0.0);
  fill(A, true, 2e-2);
  fill(M_drift_only, true, 0.0);

  SparseLU old_factors, drift_only_factors;
  old_factors.factorize(M);
  drift_only_factors.factorize(M_drift_only);

  // The patch: the region and one ring of neighbours around it.
  std::vector<types::global_dof_index> patch;
  for (unsigned int i = 0; i < m; ++i)
    for (unsigned int j = 0; j < m; ++j)
      if (in_region(i, j) || (i > 0 && in_region(i - 1, j)) ||
          (i + 1 < m && in_region(i + 1, j)) ||
          (j > 0 && in_region(i, j - 1)) || (j + 1 < m && in_region(i, j + 1)))
        patch.push_back(index(i, j));
  std::cout << "patch of " << patch.size() << " of " << n << " unknowns"
            << std::endl;

  Vector<double> r(n);
  for (unsigned int k = 0; k < n; ++k)
    r[k] = std::sin(0.3 + 1.7 * k) + 0.5;

  // Empty patch: the plain old factors.
  {
    const PatchCorrectedLU plain(old_factors, A, {});
    Vector<double>         z(n), z_old(n);
    plain.vmult(z, r);
    old_factors.vmult(z_old, r);
    std::cout << "empty patch gives M^-1 bit for bit: "
              << (std::memcmp(z.data(), z_old.data(), n * sizeof(double)) == 0
                    ? "yes"
                    : "no")
              << std::endl;
  }

  const PatchCorrectedLU corrected(old_factors, A, patch);
  {
    Vector<double> z(n), residual(n);
    corrected.vmult(z, r);
    A.residual(residual, z, r);
    double on_patch = 0;
    for (const auto k : patch)
      on_patch = std::max(on_patch, std::abs(residual[k]));
    std::cout << "preconditioned residual on the patch below 1e-13 |r|: "
              << (on_patch <= 1e-13 * r.linfty_norm() ? "yes" : "no")
              << std::endl;
  }

  const unsigned int plain_iterations     = gmres_iterations(A, r, old_factors);
  const unsigned int corrected_iterations = gmres_iterations(A, r, corrected);
  const unsigned int drift_only_iterations =
    gmres_iterations(A, r, drift_only_factors);
  std::cout << "GMRES iterations, corrected factors fewer than plain old ones: "
            << (corrected_iterations < plain_iterations ? "yes" : "no")
            << std::endl;
  std::cout << "GMRES iterations, corrected factors no more than factors that "
               "differ by the drift only: "
            << (corrected_iterations <= drift_only_iterations ? "yes" : "no")
            << std::endl;
  std::cout << "iterations: plain " << plain_iterations << ", corrected "
            << corrected_iterations << ", drift only " << drift_only_iterations
            << std::endl;
  return 0;
}
