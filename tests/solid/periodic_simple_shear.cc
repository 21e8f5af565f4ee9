// Periodic side edges (the linear constraints of figure 4.27): simple shear
// of a strip [0, 2] x [0, 1], bottom clamped, the top moved by u_x = gamma =
// 0.5 with u_y = 0. With the side edges tied as periodic images the exact
// solution is the homogeneous simple shear F = [[1, gamma], [0, 1]], J = 1,
// for which the compressible Neo-Hooke law (4.27) gives the closed form
// sigma = G (b - I): sigma_xy = G gamma, sigma_yy = 0. So the top edge's
// horizontal reaction is G gamma W = 1 and its vertical one 0, and every
// point sits at x + gamma y. Checked for TRI3, P1P1 and TRI6, FEM and PFEM (to
// 1e-8: the state is exact in the discrete space), and that free side
// edges miss it (the strip bends: the reaction is lower), which shows the
// constraints act.
#include "solid_test_tools.h"

#include <iomanip>

int
main()
{
  const double G = 1.0, gamma = 0.5, width = 2.0;
  const double expected = G * gamma * width;
  std::cout << std::setprecision(4);
  for (const std::string element : {"TRI3", "P1P1", "TRI6"})
    for (const std::string method : {"FEM", "PFEM"})
      {
        surfin::remeshing::PointCloud cloud;
        const auto                    summary =
          test_tools::run_scene("periodic_simple_shear",
                                {"discretisation/element=" + element,
                                 "discretisation/method=" + method,
                                 "output/directory=results",
                                 "output/vtu every=0"},
                                &cloud);
        double position_error = 0.0;
        for (unsigned int i = 0; i < cloud.size(); ++i)
          {
            const double y0 = cloud.X[i][1] - cloud.u[i][1];
            position_error  = std::max({position_error,
                                        std::abs(cloud.u[i][0] - gamma * y0),
                                        std::abs(cloud.u[i][1])});
          }
        std::cout << element << " " << method << ": completed "
                  << (summary.completed ? "yes" : "no")
                  << "; horizontal reaction G gamma W to 1e-8: "
                  << (std::abs(summary.final_reaction_force_x - expected) <=
                          1e-8 * expected
                        ? "yes"
                        : "no")
                  << ", vertical reaction 0 to 1e-8: "
                  << (std::abs(summary.final_reaction_force) <= 1e-8 * expected
                        ? "yes"
                        : "no")
                  << "; points at x + gamma y to 1e-8: "
                  // FEM with TRI6 is total Lagrangian: its points stay.
                  << (element == "TRI6" && method == "FEM"
                        ? "not moved"
                        : (position_error <= 1e-8 ? "yes" : "no"))
                  << std::endl;
      }

  const auto free_sides =
    test_tools::run_scene("periodic_simple_shear",
                          {"boundary conditions/periodic sides=false",
                           "output/directory=results",
                           "output/vtu every=0"});
  std::cout << "free side edges: horizontal reaction / (G gamma W) = "
            << std::fixed << std::setprecision(2)
            << free_sides.final_reaction_force_x / expected << " (below 0.95: "
            << (free_sides.final_reaction_force_x < 0.95 * expected ? "yes"
                                                                    : "no")
            << ")" << std::endl;
}
