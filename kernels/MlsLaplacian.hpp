// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief MLS Laplacian lap f_i = sum_j c_ij (f_j - f_i), c_ij the fit's Laplacian weights
/// (MlsFit.hpp): exact for polynomials of the fit's order, error O(dx^(Order - 1));
/// mlsLaplacianCoefficients() gives the same rows on the neighbour list's pattern (what an
/// implicit system assembles), like laplacianCoefficients() for the corrected operator.
#include "MlsFit.hpp"

namespace Isph {

template <class ExecSpace, int Dim, int Order, class Kernel>
void mlsLaplacian(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                  const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops, const ConstScalarView<typename ExecSpace::memory_space>& f,
                  const ScalarView<typename ExecSpace::memory_space>& lap) {
  using Ops = MlsOperators<Dim, Order, typename ExecSpace::memory_space>;
  static_assert(Order >= 2, "the MLS Laplacian needs a fit of order 2 or more");
  Kokkos::parallel_for(
      "Isph::MlsLaplacian", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s = 0.0;
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          double p[Ops::Q];
          const double wij = ops.basisAt(w, r, rn, p);
          s += ops.weight(i, Ops::laplacian, wij, p) * (f(j) - f(i));
        });
        lap(i) = s;
      });
}

/// Row coefficients a_k (aligned with nb.index) with lap f_i = sum_k a_k f(index_k): every entry
/// written (coincident points: 0), the diagonal minus the row's other entries.
template <class ExecSpace, int Dim, int Order, class Kernel>
void mlsLaplacianCoefficients(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                              const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops,
                              const ScalarView<typename ExecSpace::memory_space>& coeff) {
  using Ops = MlsOperators<Dim, Order, typename ExecSpace::memory_space>;
  static_assert(Order >= 2, "the MLS Laplacian needs a fit of order 2 or more");
  Kokkos::parallel_for(
      "Isph::MlsLaplacianCoefficients", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        size_t diag = nb.offset(i);
        double row_sum = 0.0;
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
          const int j = nb.index(k);
          double r[Dim], r2 = 0.0;
          for (int d = 0; d < Dim; ++d) {
            r[d] = nb.x(i, d) - nb.x(j, d);
            r2 += r[d] * r[d];
          }
          if (j == i) diag = k;
          double a = 0.0;
          if (r2 > 0.0) {
            double p[Ops::Q];
            const double wij = ops.basisAt(w, r, Math::sqrt(r2), p);
            a = ops.weight(i, Ops::laplacian, wij, p);
          }
          coeff(k) = a;
          row_sum += a;
        }
        coeff(diag) -= row_sum;
      });
}

}  // namespace Isph
