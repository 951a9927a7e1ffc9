// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Memory: the process's peak resident memory (getrusage) over the ranks of a
/// communicator, what a node has available per rank, and the estimate of a run's peak that the
/// preflight compares with it before anything particle-sized is allocated.
#include <fstream>
#include <mpi.h>
#include <string>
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

/// MemAvailable of this node (/proc/meminfo) shared by the ranks on it; 0 if unknown. Collective.
inline double availableBytesPerRank(MPI_Comm comm) {
  double bytes = 0.0;
  std::ifstream in("/proc/meminfo");
  for (std::string key; in >> key;) {
    double kb = 0.0;
    std::string unit;
    in >> kb >> unit;
    if (key == "MemAvailable:") bytes = kb * 1024.0;
  }
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int on_node = 1;
  MPI_Comm_size(node, &on_node);
  MPI_Comm_free(&node);
  return bytes / on_node;
}

/// The peak resident memory of a rank holding `particles` (lattice sites, an upper bound) with
/// `pairs` neighbour pairs each, from a model fitted to measured peaks (2D and 3D, 16k to 262k
/// particles per rank, Debian's Trilinos 13.2): about 80 MB of libraries and runtime, 2.2 kB per
/// particle (fields, work arrays, halo buffers) and 36 B per pair (neighbour list, Laplacian rows,
/// matrix pattern and two matrices, the multigrid hierarchies' share).
inline double estimatedPeakBytes(double particles, double pairs) {
  return 80e6 + particles * (2200.0 + 36.0 * pairs);
}

}  // namespace Isph
