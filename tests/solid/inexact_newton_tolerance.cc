// The GMRES tolerance of an inexact Newton step: strict far from the solution
// (the first iterations of a large load step of Cook's membrane, where the
// residual grows) and where the rate is unknown; in quadratic convergence a
// tenth of the weighted residual the next iterate will have (numbers of a step
// of the moderately constrained block, P1P1), capped at 1e-3 relative when a
// block is already below its threshold, and never below the strict one.
#include <surfin/solid/inexact_newton.h>

#include <cmath>
#include <iostream>

using surfin::solid::inexact_newton_tolerance;
using surfin::solid::NewtonBlock;

namespace
{
  void
  report(const char *name, const double tolerance, const double expected)
  {
    std::cout << name << ": " << tolerance << " (expected " << expected << "): "
              << (std::abs(tolerance - expected) <= 1e-12 * expected ? "yes"
                                                                     : "no")
              << std::endl;
  }
} // namespace

int
main()
{
  const double strict = 1e-10;

  // Cook's membrane TRI6, a step of 10 % of the load: r_0 = 2.461,
  // r_1 = 2765, so C = r_1 / r_0^2 = 457 and C r_1 >> 1: not quadratic.
  {
    std::array<NewtonBlock, 2> blocks;
    blocks[0] = {2765.0, 2765.0 / (2.461 * 2.461), 2.461e-8, 1.0};
    report("diverging iterate, strict",
           inexact_newton_tolerance(strict, 2765.0, blocks),
           strict * 2765.0);
  }

  // Moderately constrained block, P1P1, first iteration of a step with the
  // rate of the last step; phi weighted with K = 501.
  {
    const double               r_u = 0.164, r_phi = 1.88e-3, K = 501.0;
    const double               C_u = 2.9e-4, C_phi = 1.12e-3;
    std::array<NewtonBlock, 2> blocks;
    blocks[0]             = {r_u, C_u, 1e-8 * r_u, 1.0};
    blocks[1]             = {r_phi, C_phi, 1e-8 * r_phi, K};
    const double rhs_norm = std::sqrt(r_u * r_u + K * r_phi * K * r_phi);
    // u: C r^2 = 7.8e-6; phi: K C r^2 = 2.0e-6, the smaller.
    report("quadratic convergence, a tenth of the predicted residual",
           inexact_newton_tolerance(strict, rhs_norm, blocks),
           0.1 * K * C_phi * r_phi * r_phi);

    // Without a known rate (after a restart file or a rollback): strict.
    blocks[0].rate = blocks[1].rate = 0.0;
    report("rate unknown, strict",
           inexact_newton_tolerance(strict, rhs_norm, blocks),
           strict * rhs_norm);
  }

  // A block (the only one; TRI3 has no phi block) already below a high
  // threshold: the threshold would allow 0.1, the cap is 1e-3 relative.
  {
    std::array<NewtonBlock, 2> blocks;
    blocks[0] = {0.5, 1e-3, 1.0, 1.0};
    report("converged block, capped at 1e-3 relative",
           inexact_newton_tolerance(strict, 0.5, blocks),
           1e-3 * 0.5);
  }

  // Tiny predicted residual and threshold: not below the strict tolerance.
  {
    std::array<NewtonBlock, 2> blocks;
    blocks[0] = {1e-6, 1e-3, 1e-20, 1.0};
    report("tiny prediction, strict",
           inexact_newton_tolerance(strict, 1e-6, blocks),
           strict * 1e-6);
  }
  return 0;
}
