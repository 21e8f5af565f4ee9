// The flow of the deposition solver against an independent solution: the
// viscous gravity current of parameter_files/ded_deposition/gravity_current.prm
// (an isothermal melt rectangle spreading over a rigid floor with no slip)
// against the front of Huppert's similarity solution (J. Fluid Mech. 121
// (1982) 43-58; eta_N = 1.411 for the two-dimensional current),
//   x_N(t) = 1.411 (g q^3 t / (3 nu))^(1/5),
// with nu = eta / rho and eta = 2 eta_v (the shear viscosity of the melt,
// tests/materials/maxwell_melt). After the initial slump (t >= 2e6 ms,
// x_N >= 1.8 times the initial half width) the front must be within 5 % of
// x_N with q the current's area at that time, (stream + connection mass) /
// rho: the connection zone fills the gap under the advancing nose and adds
// area (reported, and the error against the initial q as well). The TRI3
// element on the same scene locks: its front stops far behind (shown).
#include <deal.II/base/multithread_info.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <vector>

#include "deposition_test_tools.h"

using namespace surfin;

namespace
{
  /// Runs the shipped scene into @p directory with @p extra settings;
  /// returns the columns of its history.csv.
  std::map<std::string, std::vector<double>>
  run(const std::string &directory, const std::string &extra, std::ostream &log)
  {
    deposition_test::run(
      "include " + deposition_test::scene_file("gravity_current") +
        "\nsubsection output\n set directory = " + directory +
        "\n set vtu every = 0\n set print timing = false\nend\n" + extra,
      log);
    return deposition_test::read_history(directory);
  }
} // namespace

int
main()
{
  dealii::MultithreadInfo::set_thread_limit(1);
  std::ostringstream log;

  const materials::PhaseMixtureParameters material;
  const double rho = material.melt.density, g = 9.81e-3;
  const double nu    = 2.0 * 1.0 / rho; // eta = 2 eta_v, eta_v = 1 MPa ms
  const auto   front = [&](const double q, const double t) {
    return 1.411 * std::pow(g * q * q * q * t / (3.0 * nu), 0.2);
  };

  auto         c   = run("p1p1", "", log);
  const double q_0 = (c["stream_mass"][0] + c["connection_mass"][0]) / rho;
  // The front against the similarity solution, for doc/ded_deposition.md.
  // The numbers move by a few 0.1 % from machine to machine (the remeshing
  // of the slumping rectangle follows round-off), so the test output states
  // the bounds and the table goes to front_table.txt.
  std::ofstream table("front_table.txt");
  std::cout << "P1P1, seed 0.05 mm: initial area q_0 = " << std::setprecision(4)
            << q_0 << " mm^2 (0.5 of the rectangle)" << std::endl;
  table << "   t (ms)    x_N (mm)  q (mm^2)  Huppert(q)  error  "
           "Huppert(q_0)  error"
        << std::endl;
  double worst = 0.0, worst_initial = 0.0;
  for (std::size_t i = 0; i < c["time"].size(); ++i)
    {
      const double t = c["time"][i];
      if (t < 2e6)
        continue;
      const double x = c["bead_half_width"][i];
      const double q = (c["stream_mass"][i] + c["connection_mass"][i]) / rho;
      const double error   = x / front(q, t) - 1.0,
                   initial = x / front(q_0, t) - 1.0;
      worst                = std::max(worst, std::abs(error));
      worst_initial        = std::max(worst_initial, std::abs(initial));
      if (std::fmod(t, 5e6) == 0.0)
        table << std::scientific << std::setprecision(2) << t << std::fixed
              << std::setprecision(3) << std::setw(10) << x << std::setw(10)
              << q << std::setw(12) << front(q, t) << std::setw(7)
              << std::setprecision(1) << 100.0 * error << "%"
              << std::setprecision(3) << std::setw(13) << front(q_0, t)
              << std::setw(7) << std::setprecision(1) << 100.0 * initial << "%"
              << std::defaultfloat << std::endl;
    }
  std::cout << "front within 5 % of Huppert(q(t)) at every step from 2e6 ms: "
            << (worst < 0.05 ? "yes" : "NO") << std::endl
            << "within 10 % of Huppert(q_0) (the area the connection zone "
               "adds is left out): "
            << (worst_initial < 0.10 ? "yes" : "NO") << std::endl;

  // TRI3 on the same scene.
  auto tri3 =
    run("tri3", "subsection discretisation\n set element = TRI3\nend\n", log);
  const double t_end = tri3["time"].back(),
               x_end = tri3["bead_half_width"].back();
  std::cout << "TRI3: front at t = " << std::scientific << std::setprecision(1)
            << t_end << " ms, Huppert(q_0) " << std::fixed
            << std::setprecision(2) << front(q_0, t_end)
            << " mm: locked (more than 40 % behind): "
            << (x_end < 0.6 * front(q_0, t_end) ? "yes" : "NO") << std::endl;
}
