// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The moving-least-squares (GMLS) fit behind the MLS operators of order m = 1 ... 4. Row
/// i fits the polynomial of degree m through f_i to its neighbours' f_j - f_i by weighted least
/// squares (weights W(|x_j - x_i|), the basis MlsBasis at y = (x_j - x_i)/eps, eps the support
/// radius): with M_i = sum_j W_ij p_j p_j^T it keeps z_o = M_i^{-1} t_o for each output o (the Dim
/// derivatives d/dx_d and the Laplacian, t_o their values on the basis at y = 0), and the
/// weight of neighbour j in output o is W_ij p_j . z_o. Exact for polynomials of degree <= m:
/// the gradient's error is O(dx^m), the Laplacian's O(dx^(m-1)), on any neighbourhood that
/// determines the fit (a singular one is reported, not used).
#include "MlsBasis.hpp"
#include "PairLoop.hpp"
#include "SmallDense.hpp"

namespace Isph {

template <int Dim, int Order, class MemSpace> struct MlsOperators {
  using Basis = MlsBasis<Dim, Order>;
  static constexpr int Q = Basis::size;
  static constexpr int outputs = Dim + 1;  ///< the Dim derivatives, then the Laplacian
  static constexpr int laplacian = Dim;
  Kokkos::View<double * [Dim + 1][Q], MemSpace> z;
  double inv_eps = 1.0;

  MlsOperators() = default;
  MlsOperators(int n_rows, double eps) : z(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Mls::z"), n_rows), inv_eps(1.0 / eps) {}

  /// The fit's weight W_ij and basis p_j of the pair r = x_i - x_j (|r| = rn).
  template <class Kernel> KOKKOS_INLINE_FUNCTION double basisAt(const Kernel& w, const double (&r)[Dim], double rn, double (&p)[Q]) const {
    double y[Dim];
    for (int d = 0; d < Dim; ++d) y[d] = -r[d] * inv_eps;
    Basis::evaluate(y, p);
    return w.value(rn);
  }
  /// t_o: output o's values on the basis at y = 0 (what z_o = M_i^{-1} t_o solves for).
  KOKKOS_INLINE_FUNCTION void target(int o, double (&t)[Q]) const {
    for (int q = 0; q < Q; ++q) t[q] = 0.0;
    if (o < Dim)
      t[Basis::linear(o)] = inv_eps;  // d/dx_d of y_d = (x - x_i)_d / eps at y = 0
    else if (Order >= 2)              // the Laplacian needs the quadratics (order 1: zero weights)
      for (int d = 0; d < Dim; ++d) t[Basis::square(d)] = 2.0 * inv_eps * inv_eps;
  }
  /// Weight of the pair in output o: W_ij p_j . z_o(i).
  KOKKOS_INLINE_FUNCTION double weight(int i, int o, double wij, const double (&p)[Q]) const {
    double s = 0.0;
    for (int q = 0; q < Q; ++q) s += p[q] * z(i, o, q);
    return wij * s;
  }
};

/// What a fit could not do: `rows` rows had a singular moment matrix, the first of them `row`
/// (local index) with `neighbors` neighbours (r > 0) for a basis of MlsBasis::size monomials.
struct MlsFitFailure {
  int rows = 0;
  int row = -1;
  int neighbors = 0;
  explicit operator bool() const { return rows > 0; }
};

namespace Detail {
/// M_i = sum_j W_ij p_j p_j^T (lower triangle) and the number of neighbours.
template <int Dim, int Order, class MemSpace, class Kernel>
KOKKOS_INLINE_FUNCTION int mlsMoments(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const MlsOperators<Dim, Order, MemSpace>& ops, int i,
                                      double (&M)[MlsOperators<Dim, Order, MemSpace>::Q][MlsOperators<Dim, Order, MemSpace>::Q]) {
  constexpr int Q = MlsOperators<Dim, Order, MemSpace>::Q;
  for (int a = 0; a < Q; ++a)
    for (int b = 0; b <= a; ++b) M[a][b] = 0.0;
  int count = 0;
  nb.forPairs(i, [&](size_t, int, const double(&r)[Dim], double rn) {
    double p[Q];
    const double wij = ops.basisAt(w, r, rn, p);
    for (int a = 0; a < Q; ++a) {
      const double wa = wij * p[a];
      for (int b = 0; b <= a; ++b) M[a][b] += wa * p[b];
    }
    ++count;
  });
  return count;
}
}  // namespace Detail

/// Fits every row of nb into ops.z (sized for nb.n_rows). A row whose moments are singular (fewer
/// neighbours than monomials, or neighbours on a lower-dimensional set) gets zero weights and is
/// counted in the result.
template <class ExecSpace, int Dim, int Order, class Kernel>
MlsFitFailure computeMlsFit(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                            const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops) {
  using Mem = typename ExecSpace::memory_space;
  using Ops = MlsOperators<Dim, Order, Mem>;
  constexpr int Q = Ops::Q;
  const auto z = ops.z;
  using Loc = Kokkos::MinLoc<int, int>;
  typename Loc::value_type first;  // the first singular row (val) and its neighbours (loc)
  Kokkos::parallel_reduce(
      "Isph::MlsFit", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows),
      KOKKOS_LAMBDA(int i, typename Loc::value_type& f) {
        double M[Q][Q];
        const int count = Detail::mlsMoments<Dim, Order, Mem>(nb, w, ops, i, M);
        const bool ok = choleskyFactor<Q>(M, 1e-12);
        for (int o = 0; o < Ops::outputs; ++o) {
          double t[Q];
          ops.target(o, t);
          if (ok) choleskySolve<Q>(M, t);
          for (int q = 0; q < Q; ++q) z(i, o, q) = ok ? t[q] : 0.0;
        }
        if (!ok && i < f.val) {
          f.val = i;
          f.loc = count;
        }
      },
      Loc(first));
  MlsFitFailure out;
  if (first.val >= nb.n_rows || first.val < 0) return out;
  out.row = first.val;
  out.neighbors = first.loc;
  // how many failed (the failure path only): a fitted row's derivative weights are never all zero
  Kokkos::parallel_reduce(
      "Isph::MlsFit::countSingular", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows),
      KOKKOS_LAMBDA(int i, int& bad) {
        bool zero = true;
        for (int q = 0; q < Q; ++q) zero = zero && z(i, 0, q) == 0.0;
        bad += zero ? 1 : 0;
      },
      out.rows);
  return out;
}

}  // namespace Isph
