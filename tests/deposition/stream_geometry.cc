// The stream cross section of the thesis' process, (5.47)-(5.50): v_z =
// 3.58 m/s, v_x = 24 m/min, m_dot = 290 g/min, rho_mel = 6.8e-3 g/mm^3
// give d_b = 0.5 mm and h_e = 4.5 mm (section 5.3.1). The reconstructed
// half model of figure 5.4: the point counts (thesis: 406 plate points at
// 0.025 / 0.05 mm and 6338 stream points at 0.0125 mm), the areas of the
// alpha-shape meshes of plate (exact) and stream (the half ellipse within
// 1 %), and no connection elements before the impact.
#include <deal.II/base/parameter_handler.h>

#include <surfin/base/input_error.h>
#include <surfin/deposition/stream_geometry.h>
#include <surfin/remeshing/connection_zone.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "../remeshing/remeshing_test_tools.h"

using namespace surfin;


int
main()
{
  const deposition::ProcessParameters process;
  const auto section = deposition::stream_cross_section(process, 6.8e-3);
  std::cout << std::fixed << std::setprecision(3)
            << "d_b = " << section.beam_diameter
            << " mm, w_e = " << section.width << " mm, h_e = " << section.height
            << " mm (thesis: 0.5 mm and 4.5 mm)" << std::endl;

  const deposition::DepositionGeometry geometry;
  remeshing::PointCloud                cloud;
  const unsigned int                   n_plate =
    deposition::create_deposition_points(geometry, section, cloud);
  std::cout << "plate points: " << n_plate
            << ", stream points: " << cloud.size() - n_plate
            << " (thesis: 406 and 6338)" << std::endl;

  // Each part meshed on its own.
  std::vector<remeshing::Point2> plate(cloud.X.begin(),
                                       cloud.X.begin() + n_plate),
    stream(cloud.X.begin() + n_plate, cloud.X.end());
  remeshing::AlphaShapeParameters alpha;
  alpha.alpha             = 1.4;
  alpha.length_mode       = remeshing::CharacteristicLength::constant;
  alpha.l_char            = geometry.plate_coarse_seed;
  const double plate_area = remeshing_tests::mesh_area(
    plate, remeshing::generate_alpha_shape_mesh(plate, {}, alpha, {}));
  alpha.l_char             = geometry.stream_seed;
  const double stream_area = remeshing_tests::mesh_area(
    stream, remeshing::generate_alpha_shape_mesh(stream, {}, alpha, {}));
  const double half_ellipse =
    M_PI * 0.5 * section.width * 0.5 * section.height / 2.0;
  std::cout << std::setprecision(6) << "plate area " << plate_area
            << " mm^2 (exact " << geometry.plate_width * geometry.plate_depth
            << "), stream area " << stream_area << " mm^2 (half ellipse "
            << half_ellipse << ", within 1 %: "
            << (std::abs(stream_area / half_ellipse - 1.0) < 0.01 ? "yes"
                                                                  : "NO")
            << ")" << std::endl;

  // The common mesh before the impact has no connection elements.
  remeshing::ConnectionZoneParameters connection;
  connection.gap_height = geometry.stream_seed;
  alpha.length_mode     = remeshing::CharacteristicLength::local;
  const auto delaunay   = [&]() {
    remeshing::AlphaShapeParameters all;
    all.alpha = 1e30;
    return remeshing::generate_alpha_shape_mesh(cloud.X, {}, all, {});
  }();
  cloud.d_avg = remeshing::average_neighbour_distance(cloud.X, delaunay);
  unsigned int n_connection = 0;
  for (const auto &cell :
       remeshing::generate_connected_mesh(
         cloud.X, cloud.group, {}, alpha, connection, cloud.d_avg)
         .cells)
    n_connection += remeshing::element_group(cell, cloud.group) ==
                    remeshing::ElementGroup::connection;
  std::cout << "connection elements before the impact: " << n_connection
            << std::endl;

  // Bad input.
  dealii::ParameterHandler prm;
  deposition::DepositionGeometry::declare_parameters(prm);
  prm.set("fine width", "0.63");
  deposition::DepositionGeometry bad;
  try
    {
      bad.parse_parameters(prm);
      std::cout << "fine width 0.63 accepted (wrong)" << std::endl;
    }
  catch (const InputError &error)
    {
      std::cout << error.what() << std::endl;
    }
}
