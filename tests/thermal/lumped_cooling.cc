// Cooling of a small, highly conducting body by convection and radiation
// (5.45) against the lumped-capacity solution t(T) of
// ../lumped_cooling_reference.h (Biot number h L / k below 1e-4 here).
// A 1 mm x 1 mm square of the baseplate material (Table 5.1, conductivity
// x 100) and the baseplate's surface (Table 5.2: h_c = 80e-6 W/(mm^2 K),
// eps = 0.4, theta_inf = 25 C) cools from 1000 C; the test requires the
// simulated time to reach each mean temperature within 0.5 % of t(T).
#include <deal.II/base/multithread_info.h>
#include <deal.II/grid/grid_generator.h>

#include <surfin/materials/phase_mixture.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "../lumped_cooling_reference.h"
#include "heat_test_tools.h"

using namespace dealii;
using namespace surfin::materials;

int
main()
{
  MultithreadInfo::set_thread_limit(1);
  PhaseMixtureParameters p;
  p.solid.heat_conductivity *= 100.0;
  const PhaseMixture law(p);
  PartState          plate;
  plate.initial_temperature = 25.0;

  surfin::thermal::SurfaceHeatLoss loss;
  loss.heat_transfer_coefficient = 80e-6;
  loss.emissivity                = 0.4;
  loss.ambient_temperature       = 25.0;

  Triangulation<2> triangulation;
  GridGenerator::subdivided_hyper_rectangle_with_simplices(triangulation,
                                                           {4, 4},
                                                           Point<2>(0, 0),
                                                           Point<2>(1, 1));
  heat_test::HeatProblem problem(triangulation,
                                 heat_test::caloric_material(law, plate));
  problem.heat_loss[0]       = loss;
  const double theta_initial = 1000.0;
  problem.initialize(theta_initial);

  // rho c of the solid, A / P = 1/4 mm.
  const double rho_c = p.solid.density * p.solid.specific_heat_capacity;
  const double area_over_perimeter = 0.25;
  const double dt                  = 10.0;
  double       worst = 0.0, spread = 0.0;
  std::cout << "time (ms), mean temperature (C), t(T) (ms), relative error"
            << std::endl;
  for (unsigned int step = 1; step <= 4000; ++step)
    {
      problem.advance(dt);
      // The nodal mean: the body is uniform to below 0.1 K (checked).
      const double mean  = problem.temperature.mean_value();
      spread             = std::max(spread,
                        problem.temperature.linfty_norm() -
                          *std::min_element(problem.temperature.begin(),
                                            problem.temperature.end()));
      const double t     = step * dt;
      const double t_ref = test_tools::lumped_cooling_time(
        mean, theta_initial, rho_c, area_over_perimeter, loss);
      const double error = (t - t_ref) / t_ref;
      worst              = std::max(worst, std::abs(error));
      if (step % 800 == 0)
        std::cout << std::fixed << std::setprecision(0) << std::setw(6) << t
                  << std::setprecision(2) << std::setw(9) << mean
                  << std::setw(10) << std::setprecision(1) << t_ref
                  << std::scientific << std::setprecision(2) << std::setw(11)
                  << error << std::defaultfloat << std::endl;
    }
  std::cout << "largest temperature difference in the body below 0.1 K: "
            << (spread < 0.1 ? "yes" : "NO") << std::endl
            << "time within 0.5 % of t(T) at every step: "
            << (worst < 5e-3 ? "yes" : "NO") << std::endl;
}
