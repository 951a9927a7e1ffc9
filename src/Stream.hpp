// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief STREAM triad a = b + s c measured with the run's own ranks and threads (all ranks at
/// once), for the bandwidth fractions of benchmark reports.
#include "Config.hpp"
#include <mpi.h>

namespace Isph {

/// Aggregate triad bandwidth over the ranks of comm, bytes/s (best of `repeats`). Collective.
inline double streamTriad(MPI_Comm comm, std::size_t n = std::size_t(1) << 24, int repeats = 5) {
  ScalarView<MemSpace> a("Isph::Stream::a", n), b("Isph::Stream::b", n), c("Isph::Stream::c", n);
  using Policy = Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<std::size_t>>;
  Kokkos::parallel_for(
      "Isph::Stream::init", Policy(0, n), KOKKOS_LAMBDA(std::size_t i) {
        b(i) = 1.0;
        c(i) = 2.0;
      });
  Kokkos::fence();
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    MPI_Barrier(comm);
    const double t0 = MPI_Wtime();
    Kokkos::parallel_for(
        "Isph::Stream::triad", Policy(0, n), KOKKOS_LAMBDA(std::size_t i) { a(i) = b(i) + 3.0 * c(i); });
    Kokkos::fence();
    double t = MPI_Wtime() - t0;
    MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, comm);
    best = std::min(best, t);
  }
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  return 3.0 * sizeof(double) * static_cast<double>(n) * ranks / best;
}

}  // namespace Isph
