// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Corrected gradient grad f_i = sum_j (f_j - f_i) G_i grad W_ij V_j (exact for linear f).
#include "PairLoop.hpp"

namespace Isph {

/// The gradient of f at row i, accumulated into g (used by the Laplacian too).
template <int Dim, class MemSpace, class Kernel, class Field>
KOKKOS_INLINE_FUNCTION void correctedGradientAt(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const ConstScalarView<MemSpace>& volume,
                                                const ConstTensorView<Dim, MemSpace>& G, const Field& f, int i, double (&g)[Dim]) {
  double s[Dim] = {};
  nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
    const double c = (f(j) - f(i)) * w.derivativeOverR(rn) * volume(j);
    for (int d = 0; d < Dim; ++d) s[d] += c * r[d];
  });
  for (int m = 0; m < Dim; ++m) {
    g[m] = 0.0;
    for (int n = 0; n < Dim; ++n) g[m] += G(i, m, n) * s[n];
  }
}

template <class ExecSpace, int Dim, class Kernel>
void correctedGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                       const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                       const ConstScalarView<typename ExecSpace::memory_space>& f, const PointView<Dim, typename ExecSpace::memory_space>& grad) {
  Kokkos::parallel_for(
      "Isph::CorrectedGradient", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double g[Dim];
        correctedGradientAt(nb, w, volume, G, f, i, g);
        for (int d = 0; d < Dim; ++d) grad(i, d) = g[d];
      });
}

}  // namespace Isph
