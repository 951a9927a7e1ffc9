// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Particle volumes V_i = 1 / sum_j W_ij, the self term included.
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void computeVolumes(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                    const ScalarView<typename ExecSpace::memory_space>& volume) {
  Kokkos::parallel_for(
      "Isph::Volume", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double sum = 0.0;
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
          const int j = nb.index(k);
          double r2 = 0.0;
          for (int d = 0; d < Dim; ++d) {
            const double e = nb.x(i, d) - nb.x(j, d);
            r2 += e * e;
          }
          sum += w.value(Math::sqrt(r2));
        }
        volume(i) = 1.0 / sum;
      });
}

}  // namespace Isph
