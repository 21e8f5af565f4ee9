// Two-phase Stefan problem with the tanh melt fraction (5.10) of the
// phase-mixture law, thermal only on a fixed mesh of linear triangles:
// a solid half-space at 1500 C, melting at 1670 C, its wall held at
// 2000 C from t = 0 (rho = 4510 kg/m^3, c = 520 J/(kg K), k = 16 W/(m K),
// L = 325 kJ/kg for both phases). Neumann's similarity solution puts the
// front at s(t) = 2 lambda sqrt(alpha t), alpha = k / (rho c), with lambda
// the root of
//   St_l / (exp(lambda^2) erf(lambda)) - St_s / (exp(lambda^2)
//   erfc(lambda)) = sqrt(pi) lambda,
//   St_l = c (2000 - 1670) / L,  St_s = c (1670 - 1500) / L
// (Carslaw & Jaeger, Conduction of Heat in Solids, 2nd ed., 11.2; lambda =
// 0.388150542, s = 20.28 mm at 100 s). The simulated front is where zeta =
// 1/2 (theta = theta_mlt). The test requires the front within 3 % of s for
// Delta theta = 10 K with the default melt rate, and for a range of Delta
// theta and both discretisations of the melt rate within 3 % too; the
// errors go to melt_range_table.txt (contrib/plotting/plot_stefan.py charts
// it).
#include <deal.II/base/multithread_info.h>
#include <deal.II/grid/grid_generator.h>

#include <surfin/materials/phase_mixture.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "heat_test_tools.h"

using namespace dealii;
using namespace surfin::materials;

namespace
{
  // Units g-mm-ms: W = mJ/ms.
  constexpr double rho = 4.51e-3, c = 520.0, k = 16e-3, L = 325e3;
  constexpr double theta_wall = 2000.0, theta_melt = 1670.0,
                   theta_initial = 1500.0;

  double
  neumann_lambda()
  {
    const double St_l = c * (theta_wall - theta_melt) / L;
    const double St_s = c * (theta_melt - theta_initial) / L;
    const auto   f    = [&](const double l) {
      return St_l / (std::exp(l * l) * std::erf(l)) -
             St_s / (std::exp(l * l) * std::erfc(l)) - std::sqrt(M_PI) * l;
    };
    double a = 1e-3, b = 2.0;
    for (unsigned int i = 0; i < 200; ++i)
      {
        const double m               = 0.5 * (a + b);
        (f(a) * f(m) <= 0.0 ? b : a) = m;
      }
    return 0.5 * (a + b);
  }

  /// The front position after 100 s on an 80 mm strip of 0.25 mm
  /// triangles, in steps of 0.2 s (at 80 mm the exact solution differs
  /// from the initial temperature by 5 K; holding it there moves the front
  /// by less than 0.05 %).
  double
  simulated_front(const double                                     melt_range,
                  const PhaseMixtureParameters::TransformationRate rate)
  {
    PhaseMixtureParameters p;
    p.melt.density = p.solid.density = rho;
    p.melt.specific_heat_capacity = p.solid.specific_heat_capacity = c;
    p.melt.heat_conductivity = p.solid.heat_conductivity = k;
    p.solid.specific_latent_heat                         = L;
    p.melt_temperature                                   = theta_melt;
    p.melt_range                                         = melt_range;
    p.transformation_rate                                = rate;
    const PhaseMixture law(p);
    PartState          solid;
    solid.initial_temperature = theta_initial;

    const double     length = 80.0, height = 0.25;
    Triangulation<2> triangulation;
    GridGenerator::subdivided_hyper_rectangle_with_simplices(
      triangulation, {320, 1}, Point<2>(0, 0), Point<2>(length, height));
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const double x = cell->face(f)->center()[0];
            cell->face(f)->set_boundary_id(
              x < 1e-9 ? 1 : (x > length - 1e-9 ? 2 : 0));
          }
    heat_test::HeatProblem problem(triangulation,
                                   heat_test::caloric_material(law, solid));
    problem.fixed_temperature[1] = theta_wall;
    problem.fixed_temperature[2] = theta_initial;
    problem.initialize(theta_initial);

    for (unsigned int step = 0; step < 500; ++step)
      problem.advance(200.0);

    // The nodes on y = 0, by x; the front between the two that bracket
    // theta_mlt.
    std::vector<Point<2>> support(problem.dof_handler.n_dofs());
    DoFTools::map_dofs_to_support_points(problem.mapping,
                                         problem.dof_handler,
                                         support);
    std::vector<std::pair<double, double>> profile;
    for (unsigned int i = 0; i < support.size(); ++i)
      if (support[i][1] < 1e-9)
        profile.emplace_back(support[i][0], problem.temperature[i]);
    std::sort(profile.begin(), profile.end());
    for (unsigned int i = 1; i < profile.size(); ++i)
      if (profile[i - 1].second >= theta_melt && profile[i].second < theta_melt)
        return profile[i - 1].first +
               (profile[i - 1].second - theta_melt) /
                 (profile[i - 1].second - profile[i].second) *
                 (profile[i].first - profile[i - 1].first);
    return 0.0;
  }
} // namespace

int
main()
{
  MultithreadInfo::set_thread_limit(1);
  const double lambda = neumann_lambda();
  const double alpha  = k / (rho * c);
  const double s      = 2.0 * lambda * std::sqrt(alpha * 1e5);
  std::cout << "Neumann solution: lambda = " << std::setprecision(9) << lambda
            << ", front at 100 s = " << std::setprecision(5) << s << " mm"
            << std::endl;

  // The table for contrib/plotting/plot_stefan.py. Its narrowest melt
  // ranges are sensitive to rounding (2 K with the tangent rate: 2.2 % on
  // one machine, 2.3 % on another, with other BLAS kernels), so the test
  // output states bounds and the numbers go to this file.
  std::ofstream table("melt_range_table.txt");
  table << "melt range (K), front (mm) and error (%) with the melt rate "
           "as difference quotient | as tangent (Algorithm 3)"
        << std::endl;
  double error_at_10K = 1.0;
  for (const double range : {2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
    {
      table << std::setw(5) << range;
      bool within = true;
      for (const auto rate :
           {PhaseMixtureParameters::TransformationRate::difference_quotient,
            PhaseMixtureParameters::TransformationRate::tangent})
        {
          const double front = simulated_front(range, rate);
          const double error = (front - s) / s;
          table << " | " << std::fixed << std::setprecision(3) << front
                << std::setprecision(2) << std::setw(7) << 100.0 * error
                << std::defaultfloat;
          within = within && std::abs(error) < 0.03;
          if (range == 10.0 &&
              rate ==
                PhaseMixtureParameters::TransformationRate::difference_quotient)
            error_at_10K = error;
        }
      table << std::endl;
      std::cout << "melt range " << range
                << " K: front within 3 % with both melt rates: "
                << (within ? "yes" : "no") << std::endl;
    }
  std::cout << "front within 3 % for Delta theta = 10 K: "
            << (std::abs(error_at_10K) < 0.03 ? "yes" : "NO") << std::endl;
}
