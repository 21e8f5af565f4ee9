#pragma once

#include <deal.II/base/point.h>

#include <vector>

namespace surfin
{
  namespace deposition
  {
    /**
     * The wetting angle of a bead flank (degrees, through the bead):
     * @p surface lists the bead's surface points from the contact point
     * surface[0] on, with the plate under the bead towards -x. A straight
     * line is fitted by total least squares through the points from the
     * contact point to the first one at least @p flank_length away from it;
     * the angle between -x and that line, oriented into the bead surface, is
     * returned (90: a vertical flank, above 90: overhanging). -1 if no point
     * lies that far.
     *
     * A fit over several seeds, rather than one chord, keeps the connection
     * element at the contact line and one rough surface point from deciding
     * the angle. On a round flank of radius R the fitted line is the chord
     * of the arc, so it reads the contact angle low by about
     * flank_length / (2 R) radians: 4.6 degrees on the reference bead's
     * R = 0.7 mm over 0.1 mm (tests/deposition/wetting_angle).
     */
    double
    wetting_angle(const std::vector<dealii::Point<2>> &surface,
                  const double                         flank_length);
  } // namespace deposition
} // namespace surfin
