// The wetting angle of a bead flank fitted by total least squares
// (deposition::wetting_angle): exact on straight flanks at any angle, within
// a fraction of a degree of the chord's angle when one point near the
// contact line is off the flank by half a seed, and on a round flank of
// radius R = 0.7 mm (the reference bead's size) low by half the angle
// the arc turns over the flank, as geometry says it must be.
#include <surfin/deposition/wetting_angle.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace surfin;
using dealii::Point;

namespace
{
  constexpr double seed = 0.0125, flank = 0.1;

  // Points along a straight flank from (1, 0) at the contact angle
  // @p degrees through the bead (plate under the bead towards -x).
  std::vector<Point<2>>
  straight_flank(const double degrees)
  {
    const double          theta = degrees * M_PI / 180.0;
    std::vector<Point<2>> surface;
    for (unsigned int k = 0; k < 20; ++k)
      surface.emplace_back(1.0 - k * seed * std::cos(theta),
                           k * seed * std::sin(theta));
    return surface;
  }

  // Points at arc length spacing seed along a circle of radius @p radius
  // that leaves (1, 0) at the contact angle @p degrees, curving into the
  // bead (the body on the left, as in the boundary loops).
  std::vector<Point<2>>
  round_flank(const double degrees, const double radius)
  {
    const double          theta = degrees * M_PI / 180.0;
    const Point<2>        a(1.0, 0.0);
    const Point<2>        d(-std::cos(theta), std::sin(theta));
    const Point<2>        centre(a[0] - radius * d[1], a[1] + radius * d[0]);
    const double          phi0 = std::atan2(a[1] - centre[1], a[0] - centre[0]);
    std::vector<Point<2>> surface;
    for (unsigned int k = 0; k < 20; ++k)
      {
        const double phi = phi0 + k * seed / radius;
        surface.emplace_back(centre[0] + radius * std::cos(phi),
                             centre[1] + radius * std::sin(phi));
      }
    return surface;
  }
} // namespace


int
main()
{
  std::cout << std::fixed << std::setprecision(6);
  for (const double degrees : {30.0, 60.0, 90.0, 120.0, 150.0, 175.0})
    std::cout << "straight flank at " << degrees << " deg: "
              << deposition::wetting_angle(straight_flank(degrees), flank)
              << std::endl;

  // The connection element at the contact line: the first surface point
  // half a seed off a 120 degree flank.
  {
    auto           surface = straight_flank(120.0);
    const double   theta   = 120.0 * M_PI / 180.0;
    const Point<2> normal(-std::sin(theta), -std::cos(theta));
    surface[1] += 0.5 * seed * normal;
    const double fitted = deposition::wetting_angle(surface, flank);
    const dealii::Tensor<1, 2> chord = surface[1] - surface[0];
    const double one_chord = std::atan2(chord[1], -chord[0]) * 180.0 / M_PI;
    std::cout << "120 deg flank, first point half a seed off: fitted "
              << std::setprecision(2) << fitted << " deg, first chord "
              << one_chord << " deg" << std::endl;
    if (std::abs(fitted - 120.0) > 2.0)
      std::cout << "error: the fit follows the first point" << std::endl;
  }

  // Equally spaced points on an arc are symmetric about the bisector of
  // the chord from the first to the last, so the fitted line is that chord,
  // turned from the tangent at the contact point by half the arc's angle
  // s / R (s: the arc length to the first point a flank length away).
  const double radius = 0.7;
  for (const double degrees : {100.0, 150.0})
    {
      const auto   surface = round_flank(degrees, radius);
      unsigned int last    = 0;
      while (surface[last].distance(surface[0]) < flank)
        ++last;
      const double fitted = deposition::wetting_angle(surface, flank);
      const double expected =
        degrees - 0.5 * last * seed / radius * 180.0 / M_PI;
      std::cout << "round flank R = 0.7 mm at " << degrees << " deg: fitted "
                << fitted << " deg, contact angle - s / (2 R) = " << expected
                << " deg" << std::endl;
      if (std::abs(fitted - expected) > 1e-6)
        std::cout << "error: the fit is not the chord of the arc" << std::endl;
    }

  std::vector<Point<2>> short_flank = straight_flank(120.0);
  short_flank.resize(5);
  std::cout << "flank shorter than the flank length: "
            << deposition::wetting_angle(short_flank, flank) << std::endl;
}
