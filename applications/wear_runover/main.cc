// wear_runover: friction and wear of a microstructured tool under a periodic
// sheet cut-out (thesis chapter 3). Usage:
//   wear_runover scene.prm [--output DIR] [--set "subsection/name=value" ...]
//   wear_runover --print-parameters
#include <deal.II/base/mpi.h>

#include <surfin/base/application.h>
#include <surfin/wear/wear_runover.h>

int
main(int argc, char **argv)
{
  // MPI for Trilinos' multigrid (Epetra needs it even on one process); the
  // thread count stays deal.II's default.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(
    argc, argv, dealii::numbers::invalid_unsigned_int);
  return surfin::run_application(
    argc,
    argv,
    "wear_runover",
    [](dealii::ParameterHandler &prm) {
      surfin::wear::WearRunover<2>::declare_parameters(prm);
    },
    [](dealii::ParameterHandler &prm) {
      if (prm.get_integer("dimension") == 2)
        surfin::wear::WearRunover<2>(prm).run();
      else
        surfin::wear::WearRunover<3>(prm).run();
    });
}
