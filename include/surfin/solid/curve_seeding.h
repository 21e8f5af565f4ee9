#pragma once

#include <surfin/remeshing/point_cloud.h>

#include <functional>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * Seed points on the curve @p curve (parameter 0 ... 1) with the local
     * spacing @p spacing: from the start, without the end point (the start
     * of the next curve); the count is the rounded integral of ds / h, and
     * the points split that integral evenly.
     */
    std::vector<remeshing::Point2>
    sample_curve(
      const std::function<remeshing::Point2(double)>         &curve,
      const std::function<double(const remeshing::Point2 &)> &spacing);

    /**
     * The x positions of a row of seed points across [0, @p length] with
     * @p n edges of length h = length / n: i h for i = 0 ... n, or, for a
     * @p shifted row, (i + 1/2) h for i < n with both end points added
     * (section 4.1.3.1: every other row shifted gives a regular Delaunay
     * mesh; the end points keep the side edges straight).
     */
    std::vector<double>
    row_positions(const double       length,
                  const unsigned int n,
                  const bool         shifted);
  } // namespace solid
} // namespace surfin
