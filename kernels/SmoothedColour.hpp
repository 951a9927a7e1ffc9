// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The colour function smoothed over the kernel (Shepard): c~_i = sum_j c_j W_ij V_j /
/// sum_j W_ij V_j, the particle itself included. Its corrected gradient is the interface's
/// normal field in the continuum surface force (Brackbill et al. 1992; Morris 2000).
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void smoothedColour(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                    const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstScalarView<typename ExecSpace::memory_space>& colour,
                    const ScalarView<typename ExecSpace::memory_space>& out) {
  Kokkos::parallel_for(
      "Isph::SmoothedColour", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        const double w0 = w.value(0.0) * volume(i);
        double num = colour(i) * w0, den = w0;
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
          const double wv = w.value(rn) * volume(j);
          num += colour(j) * wv;
          den += wv;
        });
        out(i) = num / den;
      });
}

}  // namespace Isph
