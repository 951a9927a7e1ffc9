// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Geometric partitioning of the owned particles with Zoltan2 (multi-jagged), giving
/// each particle its destination rank; migrate() then moves it.
#include "Particles.hpp"
#include <mpi.h>
#include <string>

namespace Isph {

struct PartitionOptions {
  std::string algorithm = "multijagged";  ///< or "rcb"
  double imbalance_tolerance = 1.05;
};

/// Destination rank of every owned particle. Collective.
template <int Dim> Kokkos::View<int*, MemSpace> partition(MPI_Comm comm, const Particles<Dim>& P, const PartitionOptions& options = {});

/// max over ranks of owned count / mean owned count (1 = perfect balance).
double loadImbalance(MPI_Comm comm, int n_owned);

} // namespace Isph
