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
  } // namespace solid
} // namespace surfin
