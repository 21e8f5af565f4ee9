#ifndef surfin_solid_inexact_newton_h
#define surfin_solid_inexact_newton_h

#include <array>

namespace surfin
{
  namespace solid
  {
    /// What the tolerance of a Newton step's linear solve depends on, for
    /// one block of the residual (forces u, phi constraint).
    struct NewtonBlock
    {
      /// Norm of the block's residual now (0: the block is absent).
      double residual = 0.0;
      /// Rate C of quadratic convergence, r_k = C r_{k-1}^2 (0: unknown).
      double rate = 0.0;
      /// Residual below which the block counts as converged.
      double threshold = 0.0;
      /// Weight of the block's equations in the linear system.
      double weight = 1.0;
    };

    /**
     * Absolute tolerance on the Euclidean norm of the (weighted) linear
     * residual for the linear solve of an inexact Newton step. Far from the
     * solution (C r > 1e-2 in a block, or C unknown) it is @p strict_relative
     * times @p rhs_norm. Once every block converges quadratically, the linear
     * residual need only be small against the residual the next iterate will
     * have, C r^2, and need not go below the convergence threshold: the
     * tolerance is a tenth of the smallest weighted max(C r^2, threshold),
     * but never looser than 1e-3 relative and never stricter than the strict
     * one.
     */
    double
    inexact_newton_tolerance(const double                      strict_relative,
                             const double                      rhs_norm,
                             const std::array<NewtonBlock, 2> &blocks);
  } // namespace solid
} // namespace surfin

#endif
