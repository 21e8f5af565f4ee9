// The plastic-strain-dependent insertion radius (4.48): nothing is
// inserted where eps_p = 0 and the mesh is fine enough, points are
// inserted where the plastic strain lowers alpha_ins, and only inside the
// adaptivity region.
//
// The cloud is the regular 10 x 10 grid of the unit square, h = l_seed =
// 0.1, with its Delaunay mesh (200 right triangles, r_c = h / sqrt(2) =
// 0.0707; every edge at least h). Default alpha_ins: 2/sqrt(3) for eps_p <=
// 0.2, linear down to 0.5 at eps_p = 1.
// 1. eps_p = 0 everywhere: r_c^max = 2 h / sqrt(3) = 0.1155 > 0.0707 and no
//    edge below l_ed^min = 0.04: nothing happens, the cloud is unchanged.
// 2. Nodal eps_p = 1 for x >= 0.5, 0 else (the strain of a triangle is the
//    mean over its corners): triangles with all corners at x >= 0.5 have
//    r_c^max = 0.5 h = 0.05 < 0.0707 and get a point (5 x 10 squares,
//    100 triangles; those on the bottom, right and top side get it on their
//    boundary edge, length h > l_ed^min), triangles with one or two
//    corners at x < 0.5 have eps_p = 2/3 or 1/3, r_c^max = 0.0773 or
//    0.1046 > 0.0707, and get none. The new points get eps_p = 1 by
//    interpolate_to_adapted_points().
// 3. The same with the region x range = 0.8, inf: only the triangles of the
//    squares at x >= 0.8, 2 x 10 squares, 40 triangles (the new points of
//    the triangles between x = 0.7 and 0.8 would lie outside).
// 4. volume_weighted_nodal_average of the cell values 1 (centroid at
//    x > 0.5) and 0: 0 left of x = 0.5, 1 right of it, 1/2 on it.

#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/point_adaptivity.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <vector>

using namespace surfin::remeshing;

namespace
{
  const double       h = 0.1;
  const unsigned int n = 10;

  void
  run(const PointCloud                &original,
      const Mesh                      &mesh,
      const std::vector<double>       &eps_p,
      const PointAdaptivityParameters &parameters)
  {
    PointCloud                  cloud = original;
    const PointAdaptivityResult result =
      adapt_points(cloud, mesh, eps_p, parameters);
    double min_x = std::numeric_limits<double>::infinity();
    for (unsigned int i = result.n_points_before; i < cloud.size(); ++i)
      min_x = std::min(min_x, cloud.X[i][0]);
    std::cout << "  inserted " << result.n_inserted_in_cells << " in cells, "
              << result.n_inserted_on_boundary << " on the boundary; removed "
              << result.n_removed() << "; points " << result.n_points_before
              << " -> " << result.n_points_after;
    if (cloud.size() > result.n_points_before)
      std::cout << ", smallest x of a new point " << min_x;
    // The strain of the new points by interpolation.
    if (!eps_p.empty() && cloud.size() > result.n_points_before)
      {
        const std::vector<double> new_eps_p =
          interpolate_to_adapted_points(result, eps_p);
        std::cout << ", their eps_p "
                  << *std::min_element(new_eps_p.begin() +
                                         result.n_points_before,
                                       new_eps_p.end())
                  << " .. "
                  << *std::max_element(new_eps_p.begin() +
                                         result.n_points_before,
                                       new_eps_p.end());
      }
    std::cout << std::endl
              << "  old points unchanged: "
              << (std::equal(original.X.begin(),
                             original.X.end(),
                             cloud.X.begin())
                    ? "yes"
                    : "no")
              << std::endl;
  }
} // namespace

int
main()
{
  try
    {
      PointCloud cloud;
      for (unsigned int j = 0; j <= n; ++j)
        for (unsigned int i = 0; i <= n; ++i)
          cloud.add_point(Point2(i * h, j * h));
      AlphaShapeParameters alpha;
      alpha.l_char    = h;
      const Mesh mesh = generate_alpha_shape_mesh(cloud.X, {}, alpha, {});

      PointAdaptivityParameters parameters;
      parameters.enable = true;
      parameters.l_seed = h;
      parameters.insertion_radius_mode =
        PointAdaptivityParameters::InsertionRadius::plastic_strain;
      std::cout << "alpha_ins(0) " << parameters.alpha_ins(0)
                << ", alpha_ins(1/3) " << parameters.alpha_ins(1. / 3)
                << ", alpha_ins(2/3) " << parameters.alpha_ins(2. / 3)
                << ", alpha_ins(1) " << parameters.alpha_ins(1) << std::endl;

      std::cout << "1. eps_p = 0" << std::endl;
      run(cloud, mesh, std::vector<double>(cloud.size(), 0.), parameters);

      std::vector<double> eps_p(cloud.size());
      for (unsigned int i = 0; i < cloud.size(); ++i)
        eps_p[i] = cloud.X[i][0] >= 0.5 - 1e-12 ? 1. : 0.;
      std::cout << "2. eps_p = 1 for x >= 0.5" << std::endl;
      run(cloud, mesh, eps_p, parameters);

      std::cout << "3. region x >= 0.8" << std::endl;
      parameters.x_range[0] = 0.8 - 1e-12;
      run(cloud, mesh, eps_p, parameters);

      std::cout << "4. nodal average of cell values" << std::endl;
      std::vector<double> cell_values;
      for (const auto &cell : mesh.cells)
        cell_values.push_back(
          cloud.X[cell[0]][0] + cloud.X[cell[1]][0] + cloud.X[cell[2]][0] > 1.5
            ? 1.
            : 0.);
      const std::vector<double> nodal =
        volume_weighted_nodal_average(cloud.X, mesh, cell_values);
      std::cout << "  at y = 0.5, x = 0.4, 0.5, 0.6:";
      for (const unsigned int i : {5 * 11 + 4, 5 * 11 + 5, 5 * 11 + 6})
        std::cout << ' ' << nodal[i];
      std::cout << std::endl;
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
