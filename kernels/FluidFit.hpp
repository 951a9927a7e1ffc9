// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The value at a boundary particle of the polynomial fitted to some of its neighbours:
/// the weighted least-squares fit of degree Order (the constant included) to the values f_j of
/// the neighbours j with data(j), weights W(|x_i - x_j|), in the monomials of
/// y_j = coordinates(x_i - x_j) (the fit's point is where y = 0). Its value there is
/// sum_j s_j f_j with s_j = W_ij P(y_j) . z, M z = e_0, M = sum_j W_ij P(y_j) P(y_j)^T: one small
/// solve per particle gives weights for every field. Exact for polynomials of degree <= Order
/// in y; Order 0 is the Shepard mean.
#include "MlsBasis.hpp"
#include "PairLoop.hpp"
#include "SmallDense.hpp"

namespace Isph {

/// The monomials of degree <= Order in Dim coordinates y, the constant first.
template <int Dim, int Order> struct FitBasis {
  static constexpr int size = Order == 0 ? 1 : MlsBasis<Dim, (Order > 0 ? Order : 1)>::size + 1;
  KOKKOS_INLINE_FUNCTION static void evaluate(const double (&y)[3], double (&p)[size]) {
    p[0] = 1.0;
    if constexpr (Order > 0) {
      double v[Dim], q[size - 1];
      for (int d = 0; d < Dim; ++d) v[d] = y[d];
      MlsBasis<Dim, Order>::evaluate(v, q);
      for (int a = 1; a < size; ++a) p[a] = q[a - 1];
    }
  }
};
/// In one coordinate (a line: 2D's plane): 1, y, ..., y^Order.
template <int Order> struct FitBasis<1, Order> {
  static constexpr int size = Order + 1;
  KOKKOS_INLINE_FUNCTION static void evaluate(const double (&y)[3], double (&p)[size]) {
    p[0] = 1.0;
    for (int a = 1; a < size; ++a) p[a] = p[a - 1] * y[0];
  }
};

/// Calls use(j, s_j) for each neighbour j of row i with data(j), with its weight in the value at
/// y = 0 of the fit in the basis B; returns false, calling nothing, if those neighbours do not
/// determine the fit (too few, or on a lower-dimensional set than the coordinates span).
/// coordinates(r, y): y (B's coordinates, scaled to O(1) over the support) from r = x_i - x_j.
template <class B, int Dim, class MemSpace, class Kernel, class Data, class Coordinates, class Use>
KOKKOS_INLINE_FUNCTION bool fitAt(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, int i, const Data& data, const Coordinates& coordinates,
                                  const Use& use) {
  constexpr int Q = B::size;
  auto basis = [&](const double(&r)[Dim], double(&p)[Q]) {
    double y[3] = {0.0, 0.0, 0.0};
    coordinates(r, y);
    B::evaluate(y, p);
  };
  double M[Q][Q] = {}, z[Q] = {};
  int count = 0;
  nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
    if (!data(j)) return;
    double p[Q];
    basis(r, p);
    const double wij = w.value(rn);
    for (int a = 0; a < Q; ++a)
      for (int b = 0; b < Q; ++b) M[a][b] += wij * p[a] * p[b];
    ++count;
  });
  z[0] = 1.0;
  if (count == 0 || !solveDense<Q>(M, z, 1e-9)) return false;
  nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
    if (!data(j)) return;
    double p[Q], s = 0.0;
    basis(r, p);
    for (int a = 0; a < Q; ++a) s += p[a] * z[a];
    use(j, w.value(rn) * s);
  });
  return true;
}

/// Unit tangents t[0 .. Dim-2] of the plane with unit normal n.
template <int Dim> KOKKOS_INLINE_FUNCTION void planeTangents(const double (&n)[Dim], double (&t)[2][Dim]) {
  if constexpr (Dim == 2) {
    t[0][0] = -n[1];
    t[0][1] = n[0];
  } else {
    int k = 0;  // the axis least aligned with n
    for (int d = 1; d < Dim; ++d)
      if (Math::abs(n[d]) < Math::abs(n[k])) k = d;
    double e[Dim] = {}, a[Dim], len = 0.0;
    e[k] = 1.0;
    for (int d = 0; d < Dim; ++d) {
      a[d] = n[(d + 1) % 3] * e[(d + 2) % 3] - n[(d + 2) % 3] * e[(d + 1) % 3];
      len += a[d] * a[d];
    }
    len = Math::sqrt(len);
    for (int d = 0; d < Dim; ++d) t[0][d] = a[d] / len;
    for (int d = 0; d < Dim; ++d) t[1][d] = n[(d + 1) % 3] * t[0][(d + 2) % 3] - n[(d + 2) % 3] * t[0][(d + 1) % 3];
  }
}

}  // namespace Isph
