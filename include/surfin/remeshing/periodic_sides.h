#pragma once

#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace surfin
{
  namespace remeshing
  {
    /// The side edges of a body are no periodic images of each other.
    class PeriodicPairingError : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * The points of the two side edges of each body that are periodic images
     * of each other (figure 4.27): per body (PointCloud::group), every point
     * tagged @p left_tag is paired with the point tagged @p right_tag at the
     * same height y, and all pairs of a body share one period x_right -
     * x_left. Returned as {left, right}, ordered by body and height. Points
     * with both tags (none in a sensible scene) are not paired.
     *
     * The displacements of a pair are tied equal, so that their placements
     * stay images of each other; heights and periods are compared within
     * @p tolerance. Throws PeriodicPairingError naming the body and the
     * height of the first point without a partner, or the first pair whose
     * period differs from the body's first one.
     */
    std::vector<std::array<unsigned int, 2>>
    periodic_pairs(const PointCloud  &cloud,
                   const std::uint8_t left_tag,
                   const std::uint8_t right_tag,
                   const double       tolerance);
  } // namespace remeshing
} // namespace surfin
