// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Corrected divergence div u_i = sum_j (u_j - u_i) . G_i grad W_ij V_j (exact for linear u).
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void correctedDivergence(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                         const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                         const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const ScalarView<typename ExecSpace::memory_space>& div) {
  Kokkos::parallel_for(
      "Isph::CorrectedDivergence", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim][Dim] = {};  // s[c][n] = sum_j (u_j - u_i)^c W'/r r^n V_j
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double f = w.derivativeOverR(rn) * volume(j);
          for (int c = 0; c < Dim; ++c)
            for (int n = 0; n < Dim; ++n) s[c][n] += (u(j, c) - u(i, c)) * f * r[n];
        });
        double d = 0.0;
        for (int c = 0; c < Dim; ++c)
          for (int n = 0; n < Dim; ++n) d += G(i, c, n) * s[c][n];
        div(i) = d;
      });
}

}  // namespace Isph
