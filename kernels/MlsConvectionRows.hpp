// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The advection operator (a . grad) with the MLS gradient as rows on the neighbour
/// list's pattern, added to `rows` (scaled): (a . grad f)_i = sum_j (f_j - f_i) a_i . c_ij, c_ij
/// the fit's derivative weights (MlsFit.hpp); the Eulerian form's counterpart of ConvectionRows.hpp.
#include "MlsFit.hpp"

namespace Isph {

/// rows_k += scale * a_i . c_ij, and the opposite on the diagonal.
template <class ExecSpace, int Dim, int Order, class Kernel>
void addMlsConvectionRows(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                          const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops, const ConstPointView<Dim, typename ExecSpace::memory_space>& a,
                          double scale, const ScalarView<typename ExecSpace::memory_space>& rows) {
  constexpr int Q = MlsOperators<Dim, Order, typename ExecSpace::memory_space>::Q;
  Kokkos::parallel_for(
      "Isph::MlsConvectionRows", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        size_t diag = nb.offset(i);
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k)
          if (nb.index(k) == i) diag = k;
        double sum = 0.0;
        nb.forPairs(i, [&](size_t k, int, const double(&r)[Dim], double rn) {
          double p[Q];
          const double wij = ops.basisAt(w, r, rn, p);
          double c = 0.0;
          for (int d = 0; d < Dim; ++d) c += a(i, d) * ops.weight(i, d, wij, p);
          c *= scale;
          rows(k) += c;
          sum += c;
        });
        rows(diag) -= sum;
      });
}

}  // namespace Isph
