// Periodic side edges (figure 4.27): periodic_pairs() pairs the points of a
// body's left and right edges at equal height and refuses sides that are no
// images (a point without partner, a period that differs along the edge);
// adapt_points() splits a side edge only together with its image, so that
// the sides stay images after point insertion.
//
// Tags: left 1, right 2. The square [0, 2]^2 with the corners and the
// interior point (1.4, 1): four triangles, each with a boundary edge of
// length 2. With l_seed = 0.8 (r_c^max = 0.924) all four exceed r_c^max
// (r_c = (1 + d^2) / (2 d) >= 1 for an apex at distance d from a side), but
// the adaptivity region x <= 0.5 admits only the left edge's midpoint
// (0, 1). Its image (2, 1) on the right edge, outside the region, must be
// inserted with it; without the pairs it is not.
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/periodic_sides.h>
#include <surfin/remeshing/point_adaptivity.h>

#include <iostream>

#include "remeshing_test_tools.h"

using namespace surfin::remeshing;

namespace
{
  constexpr std::uint8_t left = 1, right = 2;

  PointCloud
  square()
  {
    PointCloud cloud;
    cloud.add_point(Point2(0, 0), left);
    cloud.add_point(Point2(2, 0), right);
    cloud.add_point(Point2(2, 2), right);
    cloud.add_point(Point2(0, 2), left);
    cloud.add_point(Point2(1.4, 1));
    return cloud;
  }

  void
  print_pairs(const PointCloud &cloud)
  {
    try
      {
        std::cout << "  pairs:";
        for (const auto &[l, r] : periodic_pairs(cloud, left, right, 1e-9))
          std::cout << " " << l << "-" << r << " (y " << cloud.X[l][1] << ")";
        std::cout << std::endl;
      }
    catch (const PeriodicPairingError &error)
      {
        std::cout << " refused: " << error.what() << std::endl;
      }
  }
} // namespace

int
main()
{
  std::cout << "A. pairing" << std::endl;
  {
    PointCloud cloud = square();
    // A second body (group 1) above, with its own period.
    for (const double y : {3.0, 4.0})
      {
        cloud.add_point(Point2(0.5, y), left);
        cloud.add_point(Point2(3.0, y), right);
      }
    for (unsigned int p = 5; p < cloud.size(); ++p)
      cloud.group[p] = 1;
    print_pairs(cloud);

    PointCloud missing = cloud;
    missing.add_point(Point2(2, 1), right);
    std::cout << "a right point without partner:" << std::endl;
    print_pairs(missing);

    PointCloud skewed = cloud;
    skewed.X[2][0]    = 2.1;
    std::cout << "a period that differs along the edge:" << std::endl;
    print_pairs(skewed);
  }

  std::cout << "B. insertion on a side edge" << std::endl;
  for (const bool with_pairs : {false, true})
    {
      PointCloud           cloud = square();
      AlphaShapeParameters alpha;
      alpha.alpha     = 10;
      alpha.l_char    = 1;
      const Mesh mesh = generate_alpha_shape_mesh(cloud.X, {}, alpha, {});
      PointAdaptivityParameters parameters;
      parameters.enable  = true;
      parameters.l_seed  = 0.8;
      parameters.x_range = {{-1.0, 0.5}};
      const auto pairs   = periodic_pairs(cloud, left, right, 1e-9);
      const PointAdaptivityResult result =
        adapt_points(cloud,
                     mesh,
                     {},
                     parameters,
                     with_pairs ? pairs
                                : std::vector<std::array<unsigned int, 2>>());
      std::cout << (with_pairs ? "with" : "without") << " the pairs: inserted "
                << result.n_inserted_on_boundary << " on the boundary:";
      for (unsigned int p = result.n_points_before; p < cloud.size(); ++p)
        std::cout << " (" << cloud.X[p] << ") tags "
                  << static_cast<unsigned int>(cloud.boundary_tags[p]);
      std::cout << std::endl << "  boundary:";
      remeshing_tests::print_boundary(result.boundary_edges,
                                      result.loop_starts);
      print_pairs(cloud);
    }
}
