// wear_runover: friction and wear of a microstructured tool under a periodic
// sheet cut-out (thesis chapter 3). Usage:
//   wear_runover scene.prm [--output DIR] [--set "subsection/name=value" ...]
//   wear_runover --print-parameters
//   mpirun -np N wear_runover scene.prm ...   (3d; see README)
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <surfin/base/application.h>
#include <surfin/wear/wear_runover.h>

#include <algorithm>

int
main(int argc, char **argv)
{
  // MPI for the processes of a parallel run and for Trilinos' multigrid
  // (Epetra needs it even on one process). The processes on one machine
  // share its cores: more threads than cores slow the assembly down.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(
    argc, argv, dealii::numbers::invalid_unsigned_int);
  MPI_Comm node;
  MPI_Comm_split_type(
    MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  const unsigned int processes_here =
    dealii::Utilities::MPI::n_mpi_processes(node);
  MPI_Comm_free(&node);
  dealii::MultithreadInfo::set_thread_limit(
    std::max(1u, dealii::MultithreadInfo::n_cores() / processes_here));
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
