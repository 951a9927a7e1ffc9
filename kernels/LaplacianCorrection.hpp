// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Laplacian correction: the symmetric L_i solving
///   L_i : sum_j ( e_ij . A_i + r_ij (x) e_ij ) (x) e_ij (x) grad W_ij V_j = -I,
///   A_i^{kmn} = sum_j (G_i grad W_ij)^k r_ij^m r_ij^n V_j,
/// which makes the corrected Laplacian exact for quadratic fields (Trask et al. 2015).
/// A row whose system is singular gets L = 0.
///
/// Computed from moments of the neighbourhood, in one pass over the pairs: with
/// f = W'(r)/r V_j and g = f / r^2, and s = r (x) r (its independent entries),
///   b = sum f s (the gradient correction's, G = -b^{-1}),  T1 = sum f r (x) s,  A = G T1,
///   T2 = sum g r (x) s,  C = sum g s (x) s,  M[p][q] = c_q (A^T T2 + C)[p][q],
/// c_q = 1 on the diagonal pairs and 2 off it. computeCorrections() gets G and L from the same
/// pass (the step's path); computeLaplacianCorrection() takes a given G.
#include "PairLoop.hpp"
#include "SmallDense.hpp"

namespace Isph {

namespace Detail {
template <int Dim> struct CorrectionMoments {
  static constexpr int S = symSize<Dim>();
  double b[S] = {}, T1[Dim][S] = {}, T2[Dim][S] = {}, C[S][S] = {};  ///< C: upper triangle only

  template <class Kernel> KOKKOS_INLINE_FUNCTION void add(const Kernel& w, const double (&r)[Dim], double rn, double volume) {
    const double f = w.derivative(rn) / rn * volume, g = f / (rn * rn);
    double s[S];
    for (int p = 0; p < S; ++p) {
      int m, n;
      symPair<Dim>(p, m, n);
      s[p] = r[m] * r[n];
    }
    for (int p = 0; p < S; ++p) {
      b[p] += f * s[p];
      const double gs = g * s[p];
      for (int q = p; q < S; ++q) C[p][q] += gs * s[q];
    }
    for (int l = 0; l < Dim; ++l) {
      const double fr = f * r[l], gr = g * r[l];
      for (int p = 0; p < S; ++p) {
        T1[l][p] += fr * s[p];
        T2[l][p] += gr * s[p];
      }
    }
  }

  /// G = -b^{-1}; false (G = 0) if singular.
  KOKKOS_INLINE_FUNCTION bool gradientCorrection(double (&G)[Dim][Dim]) const {
    double a[Dim][Dim];
    for (int p = 0; p < S; ++p) {
      int m, n;
      symPair<Dim>(p, m, n);
      a[m][n] = a[n][m] = -b[p];
    }
    return invertDense<Dim>(a, G);
  }

  /// L from G (symmetric entries in symPair order); false (L = 0) if singular.
  KOKKOS_INLINE_FUNCTION bool laplacianCorrection(const double (&G)[Dim][Dim], double (&L)[S]) const {
    double A[Dim][S];
    for (int k = 0; k < Dim; ++k)
      for (int p = 0; p < S; ++p) {
        A[k][p] = 0.0;
        for (int l = 0; l < Dim; ++l) A[k][p] += G[k][l] * T1[l][p];
      }
    double M[S][S];
    for (int p = 0; p < S; ++p)
      for (int q = 0; q < S; ++q) {
        int a, bb;
        symPair<Dim>(q, a, bb);
        double v = p <= q ? C[p][q] : C[q][p];
        for (int k = 0; k < Dim; ++k) v += A[k][p] * T2[k][q];
        M[p][q] = (a == bb ? 1.0 : 2.0) * v;
      }
    for (int p = 0; p < S; ++p) {
      int m, n;
      symPair<Dim>(p, m, n);
      L[p] = m == n ? -1.0 : 0.0;
    }
    const bool ok = solveDense<S>(M, L);
    if (!ok)
      for (int p = 0; p < S; ++p) L[p] = 0.0;
    return ok;
  }
};

template <int Dim, class Tensors> KOKKOS_INLINE_FUNCTION void storeSymmetric(const Tensors& L, int i, const double (&l)[symSize<Dim>()]) {
  for (int q = 0; q < symSize<Dim>(); ++q) {
    int a, b;
    symPair<Dim>(q, a, b);
    L(i, a, b) = l[q];
    L(i, b, a) = l[q];
  }
}
}  // namespace Detail

/// L for a given gradient correction G.
template <class ExecSpace, int Dim, class Kernel>
void computeLaplacianCorrection(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                                const ConstScalarView<typename ExecSpace::memory_space>& volume,
                                const ConstTensorView<Dim, typename ExecSpace::memory_space>& G, const TensorView<Dim, typename ExecSpace::memory_space>& L) {
  Kokkos::parallel_for(
      "Isph::LaplacianCorrection", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        Detail::CorrectionMoments<Dim> mom;
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) { mom.add(w, r, rn, volume(j)); });
        double g[Dim][Dim], l[symSize<Dim>()];
        for (int m = 0; m < Dim; ++m)
          for (int n = 0; n < Dim; ++n) g[m][n] = G(i, m, n);
        mom.laplacianCorrection(g, l);
        Detail::storeSymmetric<Dim>(L, i, l);
      });
}

/// G and L together, from one pass over the pairs.
template <class ExecSpace, int Dim, class Kernel>
void computeCorrections(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                        const ConstScalarView<typename ExecSpace::memory_space>& volume, const TensorView<Dim, typename ExecSpace::memory_space>& G,
                        const TensorView<Dim, typename ExecSpace::memory_space>& L) {
  Kokkos::parallel_for(
      "Isph::Corrections", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        Detail::CorrectionMoments<Dim> mom;
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) { mom.add(w, r, rn, volume(j)); });
        double g[Dim][Dim], l[symSize<Dim>()];
        mom.gradientCorrection(g);
        for (int m = 0; m < Dim; ++m)
          for (int n = 0; n < Dim; ++n) G(i, m, n) = g[m][n];
        mom.laplacianCorrection(g, l);
        Detail::storeSymmetric<Dim>(L, i, l);
      });
}

}  // namespace Isph
