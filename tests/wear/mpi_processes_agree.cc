// The runover on two and on three MPI processes against one (three on the
// 2-core machine oversubscribed: p4est then gives a process cells between
// the other two', which found the master's missing constraint line and the
// periodicity a process did not see; before those fixes three processes
// differed from one by 1.5e-4 in the first passover's friction and worn
// volume, while two agreed). The 45 deg sinusoid in 3d at
// l_e = 40 um, two passovers (so the second runs on the tool worn by both
// processes' contact points), a drag over a fifth of a period with the sheet
// rezoned whenever |F - I| exceeds 0.02 (so the states and contact histories
// are carried over between the processes' cells). Both use GMRES with AMG,
// on one process with a serial matrix, on two with one distributed by rows;
// the multigrid hierarchies differ, so the solutions differ within the
// solver tolerances (GMRES 1e-8 of the Newton residual, Newton 1e-10 F_ext).
// The effective friction, the worn volume and the wear depth at every grid
// node of the tool agree to 1e-7 (relative), the rezones and increments are
// the same.
//
// What runs on one process only is refused on two, naming the parameter: the
// elastic tool and the direct linear solvers.
#include <deal.II/base/mpi.h>

#include <surfin/base/input_error.h>

#include "wear_test_tools.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;

struct Run
{
  std::vector<wear::PassoverResult> passovers;
  std::vector<double>               wear_depth;
};

Run
run(const MPI_Comm     communicator,
    const std::string &folder,
    const std::string &extra = "")
{
  dealii::ParameterHandler prm;
  wear_test::parameters<3>(prm,
                           "sinusoid",
                           0.04,
                           folder,
                           wear_test::short_drag(0.2) +
                             "subsection tool\n set sliding angle = 45\nend\n"
                             "subsection sheet\n set rezoning strain = 0.02\n"
                             "end\n"
                             "subsection wear\n set max passovers = 2\nend\n"
                             "subsection solver\n set linear solver = GMRES "
                             "with AMG\nend\n" +
                             extra);
  wear::WearRunover<3> runover(prm, communicator);
  Run                  result;
  result.passovers  = runover.run();
  result.wear_depth = runover.tool().wear_depth();
  return result;
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ofstream out;
  if (root)
    out.open("output");
  for (const std::string refused :
       {"subsection tool\n set model = elastic\nend\n",
        "subsection solver\n set linear solver = UMFPACK\nend\n"})
    try
      {
        run(MPI_COMM_WORLD, "output_refused", refused);
        out << "not refused:\n" << refused;
      }
    catch (const InputError &error)
      {
        out << "refused: " << error.what() << '\n';
      }

  const Run two = run(MPI_COMM_WORLD, "output_two_processes");
  if (!root)
    return 0;
  const Run one = run(MPI_COMM_SELF, "output_one_process");

  auto relative = [](const double a, const double b) {
    return std::abs(a - b) / std::max(std::abs(b), 1e-300);
  };
  auto yes = [](const bool b) { return b ? "yes" : "no"; };
  out << "processes: "
      << dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) << " and 1\n"
      << "passovers: " << two.passovers.size() << " and "
      << one.passovers.size() << '\n';
  for (unsigned int k = 0;
       k < std::min(two.passovers.size(), one.passovers.size());
       ++k)
    {
      const auto  &a = two.passovers[k], &b = one.passovers[k];
      const double worst =
        std::max({relative(a.mu_x, b.mu_x),
                  std::abs(a.mu_z - b.mu_z) / std::abs(b.mu_x),
                  relative(a.friction_factor, b.friction_factor),
                  relative(a.volume_per_cycle, b.volume_per_cycle),
                  relative(a.max_wear_depth, b.max_wear_depth)});
      out << "passover " << a.passover << ": mu_x " << std::setprecision(4)
          << b.mu_x << ", rezones " << a.rezones << " and " << b.rezones
          << ", increments " << a.increments << " and " << b.increments
          << "; mu_x, mu_z, m, worn volume and largest wear depth agree to "
             "1e-7: "
          << yes(worst <= 1e-7) << '\n';
      std::cout << "passover " << a.passover << " largest relative difference "
                << worst << ", Newton " << a.newton_iterations << " and "
                << b.newton_iterations << std::endl;
    }
  double largest = 0.0, difference = 0.0;
  for (unsigned int i = 0; i < one.wear_depth.size(); ++i)
    {
      largest = std::max(largest, one.wear_depth[i]);
      difference =
        std::max(difference, std::abs(two.wear_depth[i] - one.wear_depth[i]));
    }
  out << "wear depth at the " << one.wear_depth.size()
      << " grid nodes agrees to 1e-7 of its largest value: "
      << yes(two.wear_depth.size() == one.wear_depth.size() && largest > 0.0 &&
             difference <= 1e-7 * largest)
      << '\n';
  std::cout << "wear depth: largest " << largest << ", difference "
            << difference << std::endl;
}
