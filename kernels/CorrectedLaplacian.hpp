// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Corrected Laplacian (exact for quadratic fields):
///   lap f_i = 2 sum_j (L_i : e_ij (x) grad W_ij) [ (f_i - f_j)/|r_ij| - e_ij . grad f_i ] V_j,
/// with grad f_i the corrected gradient. Expanding grad f_i makes each row one sparse matrix
/// row; laplacianCoefficients() gives that row on the neighbour list's pattern, so that
/// sum_k a_k f(index_k) equals correctedLaplacian() (what the implicit solver assembles).
#include "CorrectedGradient.hpp"

namespace Isph {

namespace Detail {
/// s_ij / r with s_ij = L_i : e_ij (x) grad W_ij = W'(r) e^T L_i e: (W'/r) r^T L_i r / r^2.
template <int Dim, class MemSpace, class Kernel>
KOKKOS_INLINE_FUNCTION double laplacianPairWeightOverR(const ConstTensorView<Dim, MemSpace>& L, const Kernel& w, int i, const double (&r)[Dim], double rn) {
  double q = 0.0;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) q += r[a] * L(i, a, b) * r[b];
  return w.derivativeOverR(rn) * q / (rn * rn);
}
}  // namespace Detail

template <class ExecSpace, int Dim, class Kernel>
void correctedLaplacian(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                        const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                        const ConstTensorView<Dim, typename ExecSpace::memory_space>& L, const ConstScalarView<typename ExecSpace::memory_space>& f,
                        const ScalarView<typename ExecSpace::memory_space>& lap) {
  using Mem = typename ExecSpace::memory_space;
  Kokkos::parallel_for(
      "Isph::CorrectedLaplacian", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double g[Dim];
        correctedGradientAt(nb, w, volume, G, f, i, g);
        double sum = 0.0;
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          double eg = 0.0;
          for (int d = 0; d < Dim; ++d) eg += r[d] * g[d];
          sum += Detail::laplacianPairWeightOverR<Dim, Mem>(L, w, i, r, rn) * ((f(i) - f(j)) - eg) * volume(j);
        });
        lap(i) = 2.0 * sum;
      });
}

namespace Detail {
/// Row i's coefficients, given B_i = G_i^T b_i (how the row sees grad f_i); every entry
/// written (coincident points: 0), the diagonal last so that the row sums to zero.
template <int Dim, class MemSpace, class Kernel>
KOKKOS_INLINE_FUNCTION void laplacianRow(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const ConstScalarView<MemSpace>& volume,
                                         const ConstTensorView<Dim, MemSpace>& L, const double (&B)[Dim], int i, const ScalarView<MemSpace>& coeff) {
  size_t diag = nb.offset(i);
  double row_sum = 0.0;
  for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
    const int j = nb.index(k);
    double r[Dim], r2 = 0.0, Br = 0.0;
    for (int d = 0; d < Dim; ++d) {
      r[d] = nb.x(i, d) - nb.x(j, d);
      r2 += r[d] * r[d];
      Br += B[d] * r[d];
    }
    if (j == i) diag = k;
    double a = 0.0;
    if (r2 > 0.0) {  // -2 s_ij V_j / r from (f_i - f_j)/r, and -(B . grad W_ij) V_j from -e . grad f_i
      const double rn = Math::sqrt(r2);
      a = -2.0 * laplacianPairWeightOverR<Dim, MemSpace>(L, w, i, r, rn) * volume(j) - Br * w.derivativeOverR(rn) * volume(j);
    }
    coeff(k) = a;
    row_sum += a;
  }
  coeff(diag) -= row_sum;
}
}  // namespace Detail

/// Row coefficients a_k (aligned with nb.index) with lap f_i = sum_k a_k f(index_k). Each row
/// sums to zero: constants are in the null space. Two passes: b_i, then the row.
template <class ExecSpace, int Dim, class Kernel>
void laplacianCoefficients(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                           const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                           const ConstTensorView<Dim, typename ExecSpace::memory_space>& L, const ScalarView<typename ExecSpace::memory_space>& coeff) {
  using Mem = typename ExecSpace::memory_space;
  Kokkos::parallel_for(
      "Isph::LaplacianCoefficients", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        // b_i = 2 sum_j s_ij V_j e_ij: how the row sees grad f_i
        double b[Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double c = 2.0 * Detail::laplacianPairWeightOverR<Dim, Mem>(L, w, i, r, rn) * volume(j);
          for (int d = 0; d < Dim; ++d) b[d] += c * r[d];
        });
        double B[Dim];  // G_i^T b_i
        for (int n = 0; n < Dim; ++n) {
          B[n] = 0.0;
          for (int m = 0; m < Dim; ++m) B[n] += b[m] * G(i, m, n);
        }
        Detail::laplacianRow<Dim, Mem>(nb, w, volume, L, B, i, coeff);
      });
}

/// The same rows in one pass, from B_i = G_i^T b_i given (computeCorrections() sums it with
/// the correction tensors' moments).
template <class ExecSpace, int Dim, class Kernel>
void laplacianCoefficients(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                           const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& L,
                           const ConstPointView<Dim, typename ExecSpace::memory_space>& B, const ScalarView<typename ExecSpace::memory_space>& coeff) {
  using Mem = typename ExecSpace::memory_space;
  Kokkos::parallel_for(
      "Isph::LaplacianCoefficients", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double b[Dim];
        for (int d = 0; d < Dim; ++d) b[d] = B(i, d);
        Detail::laplacianRow<Dim, Mem>(nb, w, volume, L, b, i, coeff);
      });
}

}  // namespace Isph
