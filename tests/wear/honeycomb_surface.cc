// The scarab honeycomb tool surface (thesis 3.4.2, figure 3.14): spherical-cap
// dimples of a ball-end cutter (d = 0.3 mm, depth t = 20 um, radius a =
// sqrt(d t - t^2) = 74.8 um at the surface) on a hexagonal lattice of pitch p.
//  - the cut-out: lambda = p, lambda_lat = sqrt(3) p at 0 deg and the two
//    swapped at 30 deg;
//  - the construction against the geometry of two balls: depth t at a
//    centre, the ridge between two neighbours at (R - t) - sqrt(R^2 - p^2/4),
//    the unmilled surface (0) at the corner of a hexagon where p / sqrt(3) >
//    a;
//  - the 30 deg surface is the 0 deg one turned by 30 degrees (to
//    round-off);
//  - the sampled, C1-interpolated surface of the tool is periodic with the
//    cut-out (to 1e-12 mm), within 1 % of t of the construction inside the
//    dimples, and its mean over the cut-out for separate dimples (p > 2 a)
//    is minus two spherical caps, pi t^2 (3 R - t) / 3 each, over the
//    cut-out's area, within 1 %;
//  - its top is the unmilled surface where land is left (p = 0.14 mm) and
//    below it where the hexagons are complete (p = 0.125 mm < sqrt(3) a);
//  - h_0 is sampled at 'honeycomb/sampling spacing', else at the spacing
//    the constructor is given, else at the wear grid's: the three ways to
//    ask for 20 um samples on a 5 um wear grid give the same surface, and
//    20 um samples round the ridges more than 5 um ones (the ridge between
//    two neighbours lies lower);
//  - rounded edges (an edge radius rho, the minimum over the balls smoothed
//    with w = rho s^2): the crest of a ridge between two neighbours has the
//    radius rho (within 3 %, at rho = 2 um where the plane is many w above
//    the ridge; the balls' own curvature 1/R is the rest), the rim of a
//    separate dimple lies w ln 2 below the plane, the surface away from the
//    edges is the sharp one; with rho = 10 um, sampled at rho / 4, the
//    interpolated tool follows the rounded construction everywhere, edges
//    included, within 1 % of t, and the same surface comes out of wear
//    grids of 5 and 20 um (it no longer depends on the sheet's mesh).
#include <surfin/wear/tool_surface.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>

using namespace surfin::wear;

namespace
{
  const double pi = 3.14159265358979323846;

  ToolSurfaceParameters
  honeycomb(const double pitch, const double angle)
  {
    ToolSurfaceParameters p;
    p.shape           = "honeycomb";
    p.cutter_diameter = 0.3;
    p.dimple_depth    = 0.02;
    p.pitch           = pitch;
    p.sliding_angle   = angle;
    return p;
  }

  const char *
  yes(const bool condition)
  {
    return condition ? "yes" : "no";
  }
} // namespace


int
main()
{
  std::ofstream out("output");
  const double  R = 0.15, t = 0.02, p = 0.14;
  const auto    h0 = honeycomb(p, 0.0), h30 = honeycomb(p, 30.0);
  const double  a = h0.dimple_radius();

  out << "0 deg cut-out p x sqrt(3) p, 30 deg sqrt(3) p x p: "
      << yes(std::abs(h0.period_x() - p) < 1e-15 &&
             std::abs(h0.period_z() - std::sqrt(3.0) * p) < 1e-15 &&
             std::abs(h30.period_x() - std::sqrt(3.0) * p) < 1e-15 &&
             std::abs(h30.period_z() - p) < 1e-15)
      << '\n';

  const double ridge  = (R - t) - std::sqrt(R * R - 0.25 * p * p);
  const double corner = honeycomb_height(h0, 0.5 * p, 0.5 * p / std::sqrt(3.0));
  out << "depth t at a centre, the two-ball ridge between neighbours, the "
         "unmilled surface at a hexagon's corner: "
      << yes(std::abs(honeycomb_height(h0, 0.0, 0.0) + t) < 1e-15 &&
             std::abs(honeycomb_height(h0, 0.5 * p, 0.0) - ridge) < 1e-15 &&
             p / std::sqrt(3.0) > a && corner == 0.0)
      << '\n';

  std::mt19937                           random(7);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  double                                 turned = 0.0;
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  for (unsigned int k = 0; k < 1000; ++k)
    {
      const double x = uniform(random), z = uniform(random);
      turned =
        std::max(turned,
                 std::abs(honeycomb_height(h30, c * x - s * z, s * x + c * z) -
                          honeycomb_height(h0, x, z)));
    }
  out << "30 deg surface = 0 deg surface turned by 30 deg: "
      << yes(turned < 1e-14) << '\n';

  for (const double angle : {0.0, 30.0})
    {
      const auto           parameters = honeycomb(p, angle);
      const ToolSurface<3> tool(parameters, 0.01, 0.005);
      const double lx = parameters.period_x(), lz = parameters.period_z();
      std::uniform_real_distribution<double> in_x(0.0, lx), in_z(0.0, lz);
      double                                 periodic = 0.0, inside = 0.0;
      for (unsigned int k = 0; k < 1000; ++k)
        {
          const dealii::Point<2> xi(in_x(random), in_z(random));
          const double           h = tool.height(xi);
          periodic                 = std::max(
            {periodic,
                             std::abs(tool.height(dealii::Point<2>(xi[0] + lx, xi[1])) - h),
                             std::abs(tool.height(dealii::Point<2>(xi[0], xi[1] + lz)) - h)});
          // Inside a dimple, away from its ridges: the centre at the
          // origin's lattice, r < 0.6 a.
          const double r   = 0.6 * a * std::sqrt(0.5 + uniform(random)),
                       phi = 2 * pi * (0.5 + uniform(random));
          const dealii::Point<2> near(lx + r * std::cos(phi),
                                      r * std::sin(phi));
          inside =
            std::max(inside,
                     std::abs(tool.height(near) -
                              honeycomb_height(parameters, near[0], near[1])));
        }
      out << angle << " deg: the tool's surface periodic with the cut-out: "
          << yes(periodic < 1e-12)
          << ", within 1 % of t of the construction inside the dimples: "
          << yes(inside < 0.01 * t) << '\n';
      std::cout << angle << " deg: periodicity " << periodic
                << " mm, interpolation inside dimples " << inside << " mm"
                << std::endl;
    }

  // Separate dimples: two caps per cut-out (a centre at the origin and one
  // at the cut-out's centre).
  {
    const auto           parameters = honeycomb(0.16, 0.0);
    const ToolSurface<3> tool(parameters, 0.01, 0.005);
    const double         lx = parameters.period_x(), lz = parameters.period_z();
    const unsigned int   nx = 400, nz = 700;
    double               sum = 0.0;
    for (unsigned int i = 0; i < nx; ++i)
      for (unsigned int k = 0; k < nz; ++k)
        sum += tool.height(
          dealii::Point<2>((i + 0.5) * lx / nx, (k + 0.5) * lz / nz));
    const double mean = sum / (nx * nz);
    const double caps = -2.0 * pi * t * t * (3 * R - t) / 3.0 / (lx * lz);
    out << "p = 0.16 > 2 a: mean height two spherical caps over the cut-out "
           "within 1 %: "
        << yes(std::abs(mean - caps) < 0.01 * std::abs(caps)) << '\n';
    std::cout << "mean height " << mean << " mm, two caps " << caps << " mm"
              << std::endl;
  }

  const ToolSurface<3> with_land(honeycomb(0.14, 0.0), 0.01, 0.005),
    complete(honeycomb(0.125, 0.0), 0.01, 0.005);
  out << "top: the unmilled surface with land left (p = 0.14), below it for "
         "complete hexagons (p = 0.125): "
      << yes(with_land.top() == 0.0 && complete.top() < 0.0) << '\n';
  std::cout << "top of the complete hexagons " << complete.top() << " mm"
            << std::endl;

  ToolSurfaceParameters coarse = honeycomb(0.14, 0.0);
  coarse.sampling_spacing      = 0.02;
  const ToolSurface<3> by_parameter(coarse, 0.01, 0.005),
    by_element_size(honeycomb(0.14, 0.0), 0.04, 0.005),
    on_coarse_grid(honeycomb(0.14, 0.0), 0.04, 0.02);
  std::mt19937                           sampling_random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double                                 difference = 0.0;
  for (unsigned int i = 0; i < 200; ++i)
    {
      const dealii::Point<2> xi(0.42 * unit(sampling_random),
                                0.2425 * unit(sampling_random));
      difference = std::max(
        {difference,
         std::abs(by_parameter.height(xi) - on_coarse_grid.height(xi)),
         std::abs(by_element_size.height(xi) - on_coarse_grid.height(xi))});
    }
  // The ridge between the dimples at x = 0 and x = p, on the row z = 0.
  const dealii::Point<2> ridge_point(0.5 * p, 0.0);
  out << "20 um samples asked for by parameter and by half the element "
         "size, on wear grids of 5 and 20 um: the same surface (to 1e-15 mm): "
      << yes(difference <= 1e-15)
      << "; its ridge lower than with 5 um samples: "
      << yes(by_element_size.height(ridge_point) <
             with_land.height(ridge_point))
      << '\n';
  std::cout << "ridge at 5 um samples " << with_land.height(ridge_point)
            << " mm, at 20 um " << by_element_size.height(ridge_point) << " mm"
            << std::endl;

  {
    ToolSurfaceParameters rounded = honeycomb(p, 0.0);
    rounded.edge_radius           = 0.002;
    const double w                = rounded.edge_blend_height();
    const double slope            = 0.5 * p / std::sqrt(R * R - 0.25 * p * p);
    // Across the ridge at its midpoint (x = p / 2 on the row z = 0).
    const double dx        = 1e-5;
    const double curvature = (honeycomb_height(rounded, 0.5 * p + dx, 0.0) -
                              2.0 * honeycomb_height(rounded, 0.5 * p, 0.0) +
                              honeycomb_height(rounded, 0.5 * p - dx, 0.0)) /
                             (dx * dx);
    // The rim of a separate dimple (p > 2 a), on the row z = 0.
    ToolSurfaceParameters separate = honeycomb(0.16, 0.0);
    separate.edge_radius           = 0.002;
    const double w_rim             = separate.edge_blend_height();
    const double rim =
      honeycomb_height(separate, a, 0.0) + w_rim * std::log(2.0);
    // Away from the edges: half way from a centre to the ridge.
    const double away = honeycomb_height(rounded, 0.25 * p, 0.0) -
                        honeycomb_height(h0, 0.25 * p, 0.0);
    out << "rho = 2 um: w = rho s^2: "
        << yes(std::abs(w - 0.002 * slope * slope) < 1e-15)
        << ", crest radius of a ridge rho within 3 %: "
        << yes(std::abs(-1.0 / curvature - 0.002) < 0.03 * 0.002)
        << ", rim of a separate dimple w ln 2 below the plane: "
        << yes(std::abs(rim) < 1e-3 * w_rim)
        << ", away from the edges the sharp surface: "
        << yes(std::abs(away) < 1e-6 * t) << '\n';
    std::cout << "crest radius " << -1.0 / curvature << " mm, rim "
              << honeycomb_height(separate, a, 0.0) << " mm, away " << away
              << " mm" << std::endl;
  }
  {
    ToolSurfaceParameters rounded = honeycomb(p, 0.0);
    rounded.edge_radius           = 0.01;
    // Rounded edges are sampled at rho / 4 whatever the sheet's mesh.
    const ToolSurface<3> fine_grid(rounded, 0.01, 0.005),
      coarse_grid(rounded, 0.04, 0.02);
    std::mt19937 edge_random(13);
    double       follows = 0.0, same = 0.0;
    for (unsigned int i = 0; i < 2000; ++i)
      {
        const dealii::Point<2> xi(0.42 * unit(edge_random),
                                  0.2425 * unit(edge_random));
        const double           h = fine_grid.height(xi);
        follows =
          std::max(follows,
                   std::abs(h - honeycomb_height(rounded, xi[0], xi[1])));
        same = std::max(same, std::abs(h - coarse_grid.height(xi)));
      }
    out << "rho = 10 um sampled at rho / 4: the tool follows the rounded "
           "construction within 1 % of t: "
        << yes(follows < 0.01 * t)
        << ", the same surface on wear grids of 5 and 20 um: "
        << yes(same <= 1e-15) << '\n';
    std::cout << "rounded tool against construction " << follows
              << " mm; ridge " << fine_grid.height(ridge_point)
              << " mm; between wear grids " << same << " mm" << std::endl;
  }
}
