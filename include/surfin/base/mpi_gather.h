// Gathering plain data from all MPI processes, for drivers that keep their
// data replicated and split only the work.
#pragma once

#include <deal.II/base/mpi.h>

#include <type_traits>
#include <vector>

namespace surfin
{
  namespace base
  {
    /// All processes' @p local items, concatenated in the order of the
    /// processes, on every process (collective). Without MPI, or on one
    /// process, @p local itself.
    template <typename T>
    std::vector<T>
    all_gather_concatenated(const std::vector<T> &local,
                            const MPI_Comm        communicator)
    {
      static_assert(std::is_trivially_copyable_v<T>,
                    "the items are sent as bytes");
      if (!dealii::Utilities::MPI::job_supports_mpi() ||
          dealii::Utilities::MPI::n_mpi_processes(communicator) == 1)
        return local;
      const int              bytes = static_cast<int>(local.size() * sizeof(T));
      const std::vector<int> counts =
        dealii::Utilities::MPI::all_gather(communicator, bytes);
      std::vector<int> offsets(counts.size(), 0);
      for (unsigned int p = 1; p < counts.size(); ++p)
        offsets[p] = offsets[p - 1] + counts[p - 1];
      std::vector<T> all((offsets.back() + counts.back()) / sizeof(T));
      const int      error = MPI_Allgatherv(local.data(),
                                       bytes,
                                       MPI_BYTE,
                                       all.data(),
                                       counts.data(),
                                       offsets.data(),
                                       MPI_BYTE,
                                       communicator);
      AssertThrowMPI(error);
      return all;
    }
  } // namespace base
} // namespace surfin
