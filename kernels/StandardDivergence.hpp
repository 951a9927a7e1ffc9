// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Uncorrected SPH divergence div u_i = sum_j (u_j - u_i) . grad W_ij V_j, for comparison.
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void standardDivergence(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                        const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                        const ScalarView<typename ExecSpace::memory_space>& div) {
  Kokkos::parallel_for(
      "Isph::StandardDivergence", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s = 0.0;
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          double ur = 0.0;
          for (int d = 0; d < Dim; ++d) ur += (u(j, d) - u(i, d)) * r[d];
          s += ur * w.derivativeOverR(rn) * volume(j);
        });
        div(i) = s;
      });
}

}  // namespace Isph
