// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Gradient correction G_i = [ -sum_j r_ij (x) grad W_ij V_j ]^{-1}, which makes the
/// corrected gradient exact for linear fields. A row whose neighbourhood cannot span the space
/// gets G = 0 (its gradient is then zero rather than garbage).
#include "PairLoop.hpp"
#include "SmallDense.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void computeGradientCorrection(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                               const ConstScalarView<typename ExecSpace::memory_space>& volume, const TensorView<Dim, typename ExecSpace::memory_space>& G) {
  Kokkos::parallel_for(
      "Isph::GradientCorrection", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double b[Dim][Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double f = -w.derivativeOverR(rn) * volume(j);  // grad W = W'/r r
          for (int m = 0; m < Dim; ++m)
            for (int n = 0; n < Dim; ++n) b[m][n] += f * r[m] * r[n];
        });
        double inv[Dim][Dim];
        invertDense<Dim>(b, inv);
        for (int m = 0; m < Dim; ++m)
          for (int n = 0; n < Dim; ++n) G(i, m, n) = inv[m][n];
      });
}

}  // namespace Isph
