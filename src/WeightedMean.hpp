// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A field's volume-weighted mean over all ranks, removed (the constant null space of a
/// singular pressure system; the local sums are kernels/WeightedMean.hpp).
#include "Config.hpp"
#include <kernels/WeightedMean.hpp>
#include <mpi.h>

namespace Isph {

/// f -= sum V f / sum V, the sums over rows 0 ... n_sum - 1 of every rank, applied to rows 0 ... n_apply - 1.
template <class View> void removeVolumeWeightedMean(MPI_Comm comm, int n_sum, int n_apply, const ScalarView<MemSpace>& V, const View& f) {
  const auto sums = volumeWeightedSums(ExecSpace(), n_sum, ConstScalarView<MemSpace>(V), f);
  double local[2] = {sums.first, sums.second}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, comm);
  subtractConstant(ExecSpace(), n_apply, global[0] / global[1], f);
}

}  // namespace Isph
