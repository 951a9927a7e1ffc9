// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief MLS gradient grad f_i = sum_j c_ij (f_j - f_i), c_ij the fit's derivative weights
/// (MlsFit.hpp): exact for polynomials of the fit's order, error O(dx^Order).
#include "MlsFit.hpp"

namespace Isph {

template <class ExecSpace, int Dim, int Order, class Kernel>
void mlsGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                 const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops, const ConstScalarView<typename ExecSpace::memory_space>& f,
                 const PointView<Dim, typename ExecSpace::memory_space>& grad) {
  constexpr int Q = MlsOperators<Dim, Order, typename ExecSpace::memory_space>::Q;
  Kokkos::parallel_for(
      "Isph::MlsGradient", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double g[Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          double p[Q];
          const double wij = ops.basisAt(w, r, rn, p);
          const double df = f(j) - f(i);
          for (int d = 0; d < Dim; ++d) g[d] += ops.weight(i, d, wij, p) * df;
        });
        for (int d = 0; d < Dim; ++d) grad(i, d) = g[d];
      });
}

}  // namespace Isph
