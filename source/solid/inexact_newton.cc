#include <surfin/solid/inexact_newton.h>

#include <algorithm>
#include <limits>

namespace surfin
{
  namespace solid
  {
    double
    inexact_newton_tolerance(const double                      strict_relative,
                             const double                      rhs_norm,
                             const std::array<NewtonBlock, 2> &blocks)
    {
      const double strict    = strict_relative * rhs_norm;
      double       next      = std::numeric_limits<double>::max();
      bool         quadratic = true;
      for (const NewtonBlock &block : blocks)
        if (block.residual > 0)
          {
            quadratic = quadratic && block.rate > 0 &&
                        block.rate * block.residual <= 1e-2;
            next =
              std::min(next,
                       block.weight *
                         std::max(block.rate * block.residual * block.residual,
                                  block.threshold));
          }
      if (!quadratic || next == std::numeric_limits<double>::max())
        return strict;
      return std::max(strict, std::min(0.1 * next, 1e-3 * rhs_norm));
    }
  } // namespace solid
} // namespace surfin
