// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Positions wrapped back into [lo, hi) along the box's periodic directions.
#include "Box.hpp"
#include "Types.hpp"

namespace Isph {

template <class ExecSpace, int Dim>
void wrapIntoBox(const ExecSpace& space, int n, const Box<Dim>& box, const PointView<Dim, typename ExecSpace::memory_space>& x) {
  Kokkos::parallel_for(
      "Isph::PeriodicWrap", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d)
          if (box.periodic[d]) {
            const double L = box.length(d);
            double v = x(i, d);
            v -= L * Kokkos::Experimental::floor((v - box.lo[d]) / L);
            x(i, d) = v < box.hi[d] ? v : box.lo[d];
          }
      });
}

}  // namespace Isph
