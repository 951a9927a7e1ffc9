// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The advection operator -(a . grad) f as rows on the neighbour list's pattern, added to
/// `rows` (scaled): with the corrected gradient, (a . grad f)_i = sum_j (f_j - f_i) a_i . G_i grad W_ij V_j.
/// For particles that stay in place (Eulerian form), a = u^n linearises the advection term, and
/// the rows join the viscous ones in one implicit operator for every velocity component.
#include "PairLoop.hpp"

namespace Isph {

/// rows_k += scale * (a_i . G_i grad W_ij) V_j, and the opposite on the diagonal.
template <class ExecSpace, int Dim, class Kernel>
void addConvectionRows(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                       const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                       const ConstPointView<Dim, typename ExecSpace::memory_space>& a, double scale, const ScalarView<typename ExecSpace::memory_space>& rows) {
  Kokkos::parallel_for(
      "Isph::ConvectionRows", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double aG[Dim];  // a_i^T G_i
        for (int n = 0; n < Dim; ++n) {
          aG[n] = 0.0;
          for (int m = 0; m < Dim; ++m) aG[n] += a(i, m) * G(i, m, n);
        }
        size_t diag = nb.offset(i);
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k)
          if (nb.index(k) == i) diag = k;
        double sum = 0.0;
        nb.forPairs(i, [&](size_t k, int j, const double(&r)[Dim], double rn) {
          double c = 0.0;  // grad W_ij = W'(r) r / |r|
          for (int d = 0; d < Dim; ++d) c += aG[d] * r[d];
          c *= scale * w.derivativeOverR(rn) * volume(j);
          rows(k) += c;
          sum += c;
        });
        rows(diag) -= sum;
      });
}

}  // namespace Isph
