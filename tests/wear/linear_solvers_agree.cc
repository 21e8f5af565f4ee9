// 'solver/linear solver': KLU with the pivots reused through the passover and
// UMFPACK with fresh pivots are both exact LU factorisations, and GMRES with
// reused UMFPACK factors solves to 1e-8 of the Newton residual (or to a tenth
// of the next one once Newton converges quadratically). A passover over the
// flat rigid tool (no ploughing: a unique sliding state, mu_bar = mu) gives
// the same effective friction and worn volume with each, to 1e-8. (Their
// Newton iterations need not be equal: the last ones meet the force tolerance
// of 1e-10 F_ext near the round-off floor.)
//
// The same in 3d for UMFPACK and GMRES with reused UMFPACK (KLU is slow
// there): the 45 deg sinusoid at l_e = 40 um, drag over a fifth of a period,
// the top free in z. Until the contact closes, nothing holds the sheet in z;
// with that translation left free in the closing stage, GMRES with reused
// factors let the sheet drift and needed 3.8 times the Newton iterations
// of the direct solve over a passover (661 against 175, with 18 cut-backs);
// with the top's master vertex held in z while closing, both take the same
// path: mu_x to 1e-6 and Newton iterations within 10 %. GMRES with AMG
// (Trilinos ML, MPI initialised for Epetra) takes the same path as well.
#include <deal.II/base/mpi.h>

#include "wear_test_tools.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

wear::PassoverResult
run(const std::string &solver, const std::string &folder)
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm,
                        "flat",
                        0.02,
                        "output_" + folder,
                        "subsection solver\n set linear solver = " + solver +
                          "\nend\n");
  wear::WearRunover<2> runover(prm);
  return runover.run().front();
}

wear::PassoverResult
run_3d(const std::string &solver, const std::string &folder)
{
  dealii::ParameterHandler prm;
  wear_test::parameters<3>(prm,
                           "sinusoid",
                           0.04,
                           "output_3d_" + folder,
                           wear_test::short_drag(0.2) +
                             "subsection tool\n set sliding angle = 45\nend\n"
                             "subsection solver\n set linear solver = " +
                             solver + "\nend\n");
  wear::WearRunover<3> runover(prm);
  return runover.run().front();
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                            out("output");
  const auto                               klu     = run("KLU", "klu");
  const auto                               umfpack = run("UMFPACK", "umfpack");
  const auto gmres = run("GMRES with reused UMFPACK", "gmres");
  auto close = [](const double a, const double b, const double tolerance) {
    return std::abs(a - b) <= tolerance * std::abs(b) ? "yes" : "no";
  };
  out << "mu_x within 0.5 % of 0.15 (KLU, UMFPACK, GMRES): "
      << close(klu.mu_x, 0.15, 0.005) << ", "
      << close(umfpack.mu_x, 0.15, 0.005) << ", "
      << close(gmres.mu_x, 0.15, 0.005)
      << "\nmu_x the same to 1e-8 (UMFPACK, GMRES against KLU): "
      << close(umfpack.mu_x, klu.mu_x, 1e-8) << ", "
      << close(gmres.mu_x, klu.mu_x, 1e-8)
      << "\nworn volume the same to 1e-8 (UMFPACK, GMRES against KLU): "
      << close(umfpack.volume_per_cycle, klu.volume_per_cycle, 1e-8) << ", "
      << close(gmres.volume_per_cycle, klu.volume_per_cycle, 1e-8) << '\n';
  const auto umfpack_3d = run_3d("UMFPACK", "umfpack");
  const auto gmres_3d   = run_3d("GMRES with reused UMFPACK", "gmres");
  const auto amg_3d     = run_3d("GMRES with AMG", "amg");
  for (const auto &[name, result] :
       {std::make_pair("GMRES with reused UMFPACK", gmres_3d),
        std::make_pair("GMRES with AMG", amg_3d)})
    out << "3d, 45 deg sinusoid, " << name
        << " against UMFPACK: mu_x the same to 1e-6: "
        << close(result.mu_x, umfpack_3d.mu_x, 1e-6)
        << ", Newton iterations within 10 %: "
        << close(result.newton_iterations, umfpack_3d.newton_iterations, 0.1)
        << '\n';
  std::cout << std::setprecision(15);
  for (const auto &[name, result] : {std::make_pair("KLU", klu),
                                     std::make_pair("UMFPACK", umfpack),
                                     std::make_pair("GMRES", gmres)})
    std::cout << name << ": mu_x " << result.mu_x << " volume "
              << result.volume_per_cycle << " Newton "
              << result.newton_iterations << std::endl;
  std::cout << "3d UMFPACK: mu_x " << umfpack_3d.mu_x << " Newton "
            << umfpack_3d.newton_iterations << "\n3d GMRES: mu_x "
            << gmres_3d.mu_x << " Newton " << gmres_3d.newton_iterations
            << "\n3d AMG: mu_x " << amg_3d.mu_x << " Newton "
            << amg_3d.newton_iterations << std::endl;
}
