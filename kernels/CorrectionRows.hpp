// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The step's geometry in one pass over each row: the correction tensors G and L, the
/// Laplacian rows' gradient term B (kernels/LaplacianCorrection.hpp) and, if `coeff` has
/// entries, the corrected Laplacian's row coefficients (kernels/CorrectedLaplacian.hpp).
///
/// On the host a row's pairs are gathered once into a row buffer (r, its products s = r (x) r,
/// f = W'(r)/r V_j and g = f / r^2; kernels/PairLanes.hpp), the moments are summed from it a
/// few at a time in vector registers, and the row's coefficients
///   a_k = -(2 g_k r_k^T L_i r_k + f_k B_i . r_k),  the diagonal minus the row's sum,
/// come from the same buffer while it is still in L1. The pair-by-pair loops spent their time
/// waiting: each pair's square root and division lay on one chain with its 41 sums, which did
/// not fit the registers (measured on a perturbed 40^3 lattice, 111 pairs per row, portable
/// build: 25 + 10 ns per pair for the corrections and the rows apart, 20 ns here; AVX-512 build
/// 11 + 7 against 10.5). Device spaces and other compilers keep the
/// pair-by-pair kernels.
#include "CorrectedLaplacian.hpp"
#include "LaplacianCorrection.hpp"
#include "PairLanes.hpp"

namespace Isph {

#if ISPH_PAIR_LANES
namespace Detail {
/// A row's pairs (a chunk of at most `capacity`), structure of arrays, padded with zero
/// weights to a multiple of the lane width.
template <int Dim> struct RowBuffer {
  static constexpr int capacity = 128, S = symSize<Dim>();
  alignas(64) double r[Dim][capacity];
  alignas(64) double s[S][capacity];
  alignas(64) double f[capacity];
  alignas(64) double g[capacity];
  int n = 0, padded = 0;
  long diag = -1;  ///< the entry k of the row's own particle, if in this chunk

  /// Entries [begin, begin + count) of row i.
  template <class MemSpace, class Kernel>
  void gather(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const ConstScalarView<MemSpace>& volume, int i, size_t begin, int count) {
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = nb.x(i, d);
    n = count;
    padded = (count + Lanes::width - 1) / Lanes::width * Lanes::width;
    diag = -1;
    for (int p = 0; p < padded; ++p) {
      const bool in = p < count;
      const int j = in ? nb.index(begin + p) : i;
      if (in && j == i) diag = static_cast<long>(begin) + p;
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double e = xi[d] - nb.x(j, d);
        r[d][p] = e;
        r2 += e * e;
      }
      const bool apart = r2 > 0.0;  // coincident points (the row's own) carry no direction
      const double rr = apart ? r2 : 1.0;
      const double fp = apart ? w.derivativeOverR(Math::sqrt(rr)) * volume(j) : 0.0;
      f[p] = fp;
      g[p] = fp / rr;
#pragma GCC unroll 6
      for (int q = 0; q < S; ++q) {
        int m, n2;
        symPair<Dim>(q, m, n2);
        s[q][p] = r[m][p] * r[n2][p];
      }
    }
  }
};

/// out[k] += sum_p wt_p a_p b_p for the monomials k of [First, First + Count): degree 3
/// (a = r_l, b = s_q: MomentTables::make3) or 4 (s_q s_q': make4); each sum in a register.
template <int Dim, int Degree, int First, int Count> void sumMonomials(const RowBuffer<Dim>& B, const double* wt, double* out) {
  using V = Lanes::V;
  static constexpr MomentTables<Dim> t{};
  V acc[Count];
  for (int k = 0; k < Count; ++k) acc[k] = V{};
  for (int p = 0; p < B.padded; p += Lanes::width) {
    const V wv = Lanes::load(wt + p);
#pragma GCC unroll 16
    for (int k = 0; k < Count; ++k) {
      const double* a = Degree == 3 ? B.r[t.make3[First + k][0]] : B.s[t.make4[First + k][0]];
      const double* b = Degree == 3 ? B.s[t.make3[First + k][1]] : B.s[t.make4[First + k][1]];
      acc[k] += wv * (Lanes::load(a + p) * Lanes::load(b + p));
    }
  }
  for (int k = 0; k < Count; ++k) out[First + k] += Lanes::sum(acc[k]);
}

/// The chunk's part of every moment (CorrectionMoments: b, f r^3, g r^3, g r^4).
template <int Dim> void addMoments(const RowBuffer<Dim>& B, CorrectionMoments<Dim>& mom) {
  using V = Lanes::V;
  constexpr int S = symSize<Dim>();
  V acc[S];
  for (int q = 0; q < S; ++q) acc[q] = V{};
  for (int p = 0; p < B.padded; p += Lanes::width) {
    const V fv = Lanes::load(B.f + p);
    for (int q = 0; q < S; ++q) acc[q] += fv * Lanes::load(B.s[q] + p);
  }
  for (int q = 0; q < S; ++q) mom.b[q] += Lanes::sum(acc[q]);
  constexpr int N3 = MomentTables<Dim>::N3, N4 = MomentTables<Dim>::N4;
  constexpr int h3 = N3 / 2, h4 = N4 / 2;  // halves: each fits the registers with its operands
  sumMonomials<Dim, 3, 0, h3>(B, B.f, mom.f3);
  sumMonomials<Dim, 3, h3, N3 - h3>(B, B.f, mom.f3);
  sumMonomials<Dim, 3, 0, h3>(B, B.g, mom.g3);
  sumMonomials<Dim, 3, h3, N3 - h3>(B, B.g, mom.g3);
  sumMonomials<Dim, 4, 0, h4>(B, B.g, mom.g4);
  sumMonomials<Dim, 4, h4, N4 - h4>(B, B.g, mom.g4);
}

/// The chunk's row coefficients into coeff(begin ...); returns their sum.
template <int Dim, class Coeff>
double writeRow(const RowBuffer<Dim>& B, const double (&L)[symSize<Dim>()], const double (&b)[Dim], size_t begin, const Coeff& coeff) {
  constexpr int S = symSize<Dim>();
  double c[S];  // r^T L r = sum_q c_q s_q
  for (int q = 0; q < S; ++q) {
    int m, n;
    symPair<Dim>(q, m, n);
    c[q] = (m == n ? 2.0 : 4.0) * L[q];  // with the 2 of 2 g r^T L r
  }
  double sum = 0.0;
  for (int p = 0; p < B.n; ++p) {
    double q = 0.0, br = 0.0;
    for (int k = 0; k < S; ++k) q += c[k] * B.s[k][p];
    for (int d = 0; d < Dim; ++d) br += b[d] * B.r[d][p];
    const double a = -(B.g[p] * q + B.f[p] * br);
    coeff(begin + p) = a;
    sum += a;
  }
  return sum;
}
}  // namespace Detail
#endif

/// G, L and B for every row and, if coeff has entries, the Laplacian's rows (aligned with
/// nb.index; each row sums to zero). Equals computeCorrections() followed by
/// laplacianCoefficients() to rounding.
template <class ExecSpace, int Dim, class Kernel>
void computeCorrectionsAndRows(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                               const ConstScalarView<typename ExecSpace::memory_space>& volume, const TensorView<Dim, typename ExecSpace::memory_space>& G,
                               const TensorView<Dim, typename ExecSpace::memory_space>& L, const PointView<Dim, typename ExecSpace::memory_space>& B,
                               const ScalarView<typename ExecSpace::memory_space>& coeff) {
  using Mem = typename ExecSpace::memory_space;
  const bool rows = coeff.extent(0) > 0;
#if ISPH_PAIR_LANES
  if constexpr (runsOnHost<ExecSpace>()) {
    constexpr int S = symSize<Dim>();
    // a host lambda: the row buffer and the vector registers are the host's
    Kokkos::parallel_for("Isph::CorrectionRows", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), [=](int i) {
      Detail::RowBuffer<Dim> buf;
      Detail::CorrectionMoments<Dim> mom;
      const size_t begin = nb.offset(i), end = nb.offset(i + 1);
      const int cap = Detail::RowBuffer<Dim>::capacity;
      for (size_t c = begin; c < end; c += cap) {
        buf.gather(nb, w, volume, i, c, static_cast<int>(end - c < size_t(cap) ? end - c : cap));
        Detail::addMoments(buf, mom);
      }
      double g[Dim][Dim], l[S], b[Dim];
      mom.gradientCorrection(g);
      for (int m = 0; m < Dim; ++m)
        for (int n = 0; n < Dim; ++n) G(i, m, n) = g[m][n];
      mom.laplacianCorrection(g, l);
      Detail::storeSymmetric<Dim>(L, i, l);
      Detail::rowGradientTerm<Dim>(mom, g, l, b);
      for (int d = 0; d < Dim; ++d) B(i, d) = b[d];
      if (!rows) return;
      double sum = 0.0;
      long diag = buf.diag;
      if (end - begin <= size_t(cap)) {  // the one chunk is still in the buffer
        sum = Detail::writeRow(buf, l, b, begin, coeff);
      } else {
        for (size_t c = begin; c < end; c += cap) {
          buf.gather(nb, w, volume, i, c, static_cast<int>(end - c < size_t(cap) ? end - c : cap));
          if (buf.diag >= 0) diag = buf.diag;
          sum += Detail::writeRow(buf, l, b, c, coeff);
        }
      }
      coeff(diag >= 0 ? static_cast<size_t>(diag) : begin) -= sum;
    });
    return;
  }
#endif
  computeCorrections(space, nb, w, volume, G, L, B);
  if (rows) laplacianCoefficients(space, nb, w, volume, ConstTensorView<Dim, Mem>(L), ConstPointView<Dim, Mem>(B), coeff);
}

}  // namespace Isph
