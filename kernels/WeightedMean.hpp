// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Volume-weighted sums for removing a field's mean (the constant null space of a
/// singular pressure system): sum_i V_i f_i and sum_i V_i over rows 0 ... n - 1, and f -= mean.
#include "Types.hpp"

namespace Isph {

template <class ExecSpace, class View>
Kokkos::pair<double, double> volumeWeightedSums(const ExecSpace& space, int n, const ConstScalarView<typename ExecSpace::memory_space>& V, const View& f) {
  double vf = 0.0, v = 0.0;
  Kokkos::parallel_reduce(
      "Isph::WeightedMean::field", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i, double& a) { a += V(i) * f(i); }, vf);
  Kokkos::parallel_reduce(
      "Isph::WeightedMean::volume", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i, double& a) { a += V(i); }, v);
  return {vf, v};
}

template <class ExecSpace, class View> void subtractConstant(const ExecSpace& space, int n, double c, const View& f) {
  Kokkos::parallel_for(
      "Isph::WeightedMean::subtract", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) { f(i) -= c; });
}

}  // namespace Isph
