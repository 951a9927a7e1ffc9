// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The process's peak resident memory (getrusage), over the ranks of a communicator.
#include <mpi.h>
#include <sys/resource.h>

namespace Isph {

struct MemoryHighWater {
  double max_rank_bytes = 0.0;  ///< the largest rank's peak
  double sum_bytes = 0.0;       ///< summed over ranks
};

/// Collective.
inline MemoryHighWater memoryHighWater(MPI_Comm comm) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  const double rss = static_cast<double>(ru.ru_maxrss) * 1024.0;
  MemoryHighWater m;
  MPI_Allreduce(&rss, &m.max_rank_bytes, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&rss, &m.sum_bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
  return m;
}

}  // namespace Isph
