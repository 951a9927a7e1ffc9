// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Uncorrected (Brookshaw / Morris) SPH Laplacian
///   lap f_i = 2 sum_j (f_i - f_j) (r_ij . grad W_ij) / |r_ij|^2 V_j, for comparison.
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void standardLaplacian(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                       const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstScalarView<typename ExecSpace::memory_space>& f,
                       const ScalarView<typename ExecSpace::memory_space>& lap) {
  Kokkos::parallel_for(
      "Isph::StandardLaplacian", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s = 0.0;
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) { s += (f(i) - f(j)) * w.derivativeOverR(rn) * volume(j); });
        lap(i) = 2.0 * s;
      });
}

}  // namespace Isph
