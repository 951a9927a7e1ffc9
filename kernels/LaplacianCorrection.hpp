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
/// c_q = 1 on the diagonal pairs and 2 off it. The pass sums each distinct monomial of T1, T2
/// and C once (41 sums per pair in 3D instead of 63). computeCorrections() gets G and L from
/// the same pass (the step's path); computeLaplacianCorrection() takes a given G.
#include "PairLoop.hpp"
#include "SmallDense.hpp"

namespace Isph {

namespace Detail {
/// The distinct monomials of r of degrees 3 and 4 (10 and 15 in 3D, 4 and 5 in 2D): T1, T2 and
/// C hold each of them several times (r_l s_p, s_p s_q), so the pair loop sums each once.
template <int Dim> struct MomentTables {
  static constexpr int S = symSize<Dim>();
  static constexpr int N3 = Dim == 2 ? 4 : 10, N4 = Dim == 2 ? 5 : 15;
  int of3[Dim][S] = {}, of4[S][S] = {};      ///< the monomial r_l s_p, and s_p s_q
  int make3[N3][2] = {}, make4[N4][2] = {};  ///< a product making each: (l, p), (p, q)

  static constexpr void pairOf(int p, int& m, int& n) {
    constexpr int m2[3] = {0, 0, 1}, n2[3] = {0, 1, 1}, m3[6] = {0, 0, 0, 1, 1, 2}, n3[6] = {0, 1, 2, 1, 2, 2};
    m = Dim == 2 ? m2[p] : m3[p];
    n = Dim == 2 ? n2[p] : n3[p];
  }
  /// Index of the exponent vector e in list[0, count), appended if new.
  template <int N> static constexpr int find(int (&list)[N][Dim], int& count, const int (&e)[Dim]) {
    for (int k = 0; k < count; ++k) {
      bool same = true;
      for (int d = 0; d < Dim; ++d) same = same && list[k][d] == e[d];
      if (same) return k;
    }
    for (int d = 0; d < Dim; ++d) list[count][d] = e[d];
    return count++;
  }
  constexpr MomentTables() {
    int e3[N3][Dim] = {}, e4[N4][Dim] = {}, n3 = 0, n4 = 0;
    for (int p = 0; p < S; ++p) {
      int m = 0, n = 0;
      pairOf(p, m, n);
      for (int l = 0; l < Dim; ++l) {
        int e[Dim] = {};
        ++e[l], ++e[m], ++e[n];
        const int k = find(e3, n3, e);
        of3[l][p] = k;
        make3[k][0] = l;
        make3[k][1] = p;
      }
      for (int q = 0; q < S; ++q) {
        int a = 0, b = 0, e[Dim] = {};
        pairOf(q, a, b);
        ++e[m], ++e[n], ++e[a], ++e[b];
        const int k = find(e4, n4, e);
        of4[p][q] = k;
        make4[k][0] = p;
        make4[k][1] = q;
      }
    }
  }
};

template <int Dim> struct CorrectionMoments {
  static constexpr int S = symSize<Dim>();
  using Tables = MomentTables<Dim>;
  static constexpr int N3 = Tables::N3, N4 = Tables::N4;
  double b[S] = {}, f3[N3] = {}, g3[N3] = {}, g4[N4] = {};  ///< sum f s, f r^3, g r^3, g r^4 (monomials)

  template <class Kernel> KOKKOS_INLINE_FUNCTION void add(const Kernel& w, const double (&r)[Dim], double rn, double volume) {
    constexpr Tables t{};
    const double f = w.derivativeOverR(rn) * volume, g = f / (rn * rn);
    double s[S];
    for (int p = 0; p < S; ++p) {
      int m, n;
      symPair<Dim>(p, m, n);
      s[p] = r[m] * r[n];
      b[p] += f * s[p];
    }
    for (int k = 0; k < N3; ++k) {
      const double v = r[t.make3[k][0]] * s[t.make3[k][1]];
      f3[k] += f * v;
      g3[k] += g * v;
    }
    for (int k = 0; k < N4; ++k) g4[k] += g * (s[t.make4[k][0]] * s[t.make4[k][1]]);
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
    constexpr Tables t{};
    double A[Dim][S];
    for (int k = 0; k < Dim; ++k)
      for (int p = 0; p < S; ++p) {
        A[k][p] = 0.0;
        for (int l = 0; l < Dim; ++l) A[k][p] += G[k][l] * f3[t.of3[l][p]];
      }
    double M[S][S];
    for (int p = 0; p < S; ++p)
      for (int q = 0; q < S; ++q) {
        int a, bb;
        symPair<Dim>(q, a, bb);
        double v = g4[t.of4[p][q]];
        for (int k = 0; k < Dim; ++k) v += A[k][p] * g3[t.of3[k][q]];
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

/// B = G^T b with b = 2 sum_j (e^T L e) W'(r) e V_j, how the Laplacian's row sees the
/// corrected gradient (kernels/CorrectedLaplacian.hpp): b_d = 2 sum_ab L_ab (g r^3)_abd.
template <int Dim>
KOKKOS_INLINE_FUNCTION void rowGradientTerm(const CorrectionMoments<Dim>& mom, const double (&G)[Dim][Dim], const double (&L)[symSize<Dim>()],
                                            double (&B)[Dim]) {
  constexpr MomentTables<Dim> t{};
  double b[Dim];
  for (int d = 0; d < Dim; ++d) {
    b[d] = 0.0;
    for (int p = 0; p < symSize<Dim>(); ++p) {
      int m, n;
      symPair<Dim>(p, m, n);
      b[d] += (m == n ? 2.0 : 4.0) * L[p] * mom.g3[t.of3[d][p]];
    }
  }
  for (int n = 0; n < Dim; ++n) {
    B[n] = 0.0;
    for (int m = 0; m < Dim; ++m) B[n] += b[m] * G[m][n];
  }
}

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

/// G and L together, from one pass over the pairs; if B has rows, also the Laplacian rows'
/// gradient term (rowGradientTerm), which saves laplacianCoefficients() a pass.
template <class ExecSpace, int Dim, class Kernel>
void computeCorrections(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                        const ConstScalarView<typename ExecSpace::memory_space>& volume, const TensorView<Dim, typename ExecSpace::memory_space>& G,
                        const TensorView<Dim, typename ExecSpace::memory_space>& L, const PointView<Dim, typename ExecSpace::memory_space>& B = {}) {
  const bool with_b = B.extent(0) > 0;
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
        if (with_b) {
          double b[Dim];
          Detail::rowGradientTerm<Dim>(mom, g, l, b);
          for (int d = 0; d < Dim; ++d) B(i, d) = b[d];
        }
      });
}

}  // namespace Isph
