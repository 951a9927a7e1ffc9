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

/// This process's peak resident memory so far, bytes.
inline double peakResidentBytes() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) * 1024.0;
}

/// Collective.
inline MemoryHighWater memoryHighWater(MPI_Comm comm) {
  const double rss = peakResidentBytes();
  MemoryHighWater m;
  MPI_Allreduce(&rss, &m.max_rank_bytes, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&rss, &m.sum_bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
  return m;
}

/// The largest rank's growth of peak resident memory over `baseline` (its peak before anything
/// particle-sized existed) per owned particle: what one more particle costs. Collective.
inline double marginalBytesPerParticle(MPI_Comm comm, double baseline, long long owned) {
  double b = (peakResidentBytes() - baseline) / static_cast<double>(owned > 0 ? owned : 1);
  MPI_Allreduce(MPI_IN_PLACE, &b, 1, MPI_DOUBLE, MPI_MAX, comm);
  return b;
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
/// `pairs` each within the kernel support, from a model fitted to measured peaks (bench_3d 216k
/// at skin 1.5: 924 MB; 2D Taylor-Green 65k: 220 MB; Debian's Trilinos 13.2): about 80 MB of
/// libraries and runtime, 1.25 kB per particle (fields, ghosts, work arrays, halo buffers,
/// Krylov bases) and 25 B per pair (neighbour list, matrix pattern, the matrices' values, the
/// multigrid hierarchy's share). No pair list within support plus skin is kept (the skin only
/// widens the halo), so the skin does not enter.
inline double estimatedPeakBytes(double particles, double pairs) {
  return 80e6 + particles * (1250.0 + 25.0 * pairs);
}

}  // namespace Isph
