// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Where the particles go at a neighbour rebuild on more than one rank: a new partition
/// (Zoltan2, src/Partitioner.hpp) when the load is out of balance, else each particle that
/// crossed into another rank's box is sent there (src/Migration.hpp). Timed as the step's
/// "repartition" or "migrate" phase.
#include "Migration.hpp"
#include "Partitioner.hpp"
#include "PhaseTimer.hpp"
#include "ProjectionSettings.hpp"

namespace Isph {

template <int Dim>
void redistribute(MPI_Comm comm, Particles<Dim>& P, Partitioner<Dim>& partitioner, double imbalance_threshold, PhaseTimer& timer, SolverCounts& counts) {
  if (loadImbalance(comm, P.n_owned) > imbalance_threshold) {
    auto t = timer.time("repartition");
    ++counts.repartitions;
    migrate(comm, P, Kokkos::View<const int*, MemSpace>(partitioner.partition(P)));
  } else {
    auto t = timer.time("migrate");  // particles that crossed into another rank's box
    migrate(comm, P, Kokkos::View<const int*, MemSpace>(partitioner.assign(P)));
  }
}

}  // namespace Isph
