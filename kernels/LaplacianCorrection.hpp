// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Laplacian correction: the symmetric L_i solving
///   L_i : sum_j ( e_ij . A_i + r_ij (x) e_ij ) (x) e_ij (x) grad W_ij V_j = -I,
///   A_i^{kmn} = sum_j (G_i grad W_ij)^k r_ij^m r_ij^n V_j,
/// which makes the corrected Laplacian exact for quadratic fields (Trask et al. 2015).
/// A row whose system is singular gets L = 0.
#include "PairLoop.hpp"
#include "SmallDense.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void computeLaplacianCorrection(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                                const ConstScalarView<typename ExecSpace::memory_space>& volume,
                                const ConstTensorView<Dim, typename ExecSpace::memory_space>& G, const TensorView<Dim, typename ExecSpace::memory_space>& L) {
  constexpr int S = symSize<Dim>();
  Kokkos::parallel_for(
      "Isph::LaplacianCorrection", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        // A^{k,(mn)}: third moments seen through the gradient correction, symmetric in (m, n)
        double A[Dim][S] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double f = w.derivative(rn) / rn * volume(j);
          double gw[Dim];
          for (int k = 0; k < Dim; ++k) {
            gw[k] = 0.0;
            for (int l = 0; l < Dim; ++l) gw[k] += G(i, k, l) * r[l];
            gw[k] *= f;
          }
          for (int p = 0; p < S; ++p) {
            int m, n;
            symPair<Dim>(p, m, n);
            for (int k = 0; k < Dim; ++k) A[k][p] += gw[k] * r[m] * r[n];
          }
        });
        // M[(mn)][(ab)] L_(ab) = -delta_mn; off-diagonal L_ab appears twice in L : (e (x) grad W)
        double M[S][S] = {};
        double rhs[S];
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double f = w.derivative(rn) / rn * volume(j) / rn;  // e^a grad W^b V_j = f r^a r^b
          double t[S];
          for (int p = 0; p < S; ++p) {
            int m, n;
            symPair<Dim>(p, m, n);
            double eA = 0.0;
            for (int k = 0; k < Dim; ++k) eA += r[k] * A[k][p];
            t[p] = (eA + r[m] * r[n]) / rn;
          }
          for (int q = 0; q < S; ++q) {
            int a, b;
            symPair<Dim>(q, a, b);
            const double eg = f * r[a] * r[b] * (a == b ? 1.0 : 2.0);
            for (int p = 0; p < S; ++p) M[p][q] += t[p] * eg;
          }
        });
        for (int p = 0; p < S; ++p) {
          int m, n;
          symPair<Dim>(p, m, n);
          rhs[p] = m == n ? -1.0 : 0.0;
        }
        const bool ok = solveDense<S>(M, rhs);
        for (int q = 0; q < S; ++q) {
          int a, b;
          symPair<Dim>(q, a, b);
          L(i, a, b) = ok ? rhs[q] : 0.0;
          L(i, b, a) = ok ? rhs[q] : 0.0;
        }
      });
}

}  // namespace Isph
