// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Uncorrected SPH gradient grad f_i = sum_j (f_j - f_i) grad W_ij V_j, for comparison.
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void standardGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                      const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstScalarView<typename ExecSpace::memory_space>& f,
                      const PointView<Dim, typename ExecSpace::memory_space>& grad) {
  Kokkos::parallel_for(
      "Isph::StandardGradient", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double c = (f(j) - f(i)) * w.derivativeOverR(rn) * volume(j);
          for (int d = 0; d < Dim; ++d) s[d] += c * r[d];
        });
        for (int d = 0; d < Dim; ++d) grad(i, d) = s[d];
      });
}

}  // namespace Isph
