// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief MLS divergence div u_i = sum_j sum_d c_ij^d (u_j - u_i)_d, c_ij^d the fit's
/// derivative weights (MlsFit.hpp): exact for polynomial fields of the fit's order.
#include "MlsFit.hpp"

namespace Isph {

template <class ExecSpace, int Dim, int Order, class Kernel>
void mlsDivergence(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                   const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                   const ScalarView<typename ExecSpace::memory_space>& div) {
  constexpr int Q = MlsOperators<Dim, Order, typename ExecSpace::memory_space>::Q;
  Kokkos::parallel_for(
      "Isph::MlsDivergence", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s = 0.0;
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          double p[Q];
          const double wij = ops.basisAt(w, r, rn, p);
          for (int d = 0; d < Dim; ++d) s += ops.weight(i, d, wij, p) * (u(j, d) - u(i, d));
        });
        div(i) = s;
      });
}

}  // namespace Isph
