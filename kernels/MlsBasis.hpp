// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The polynomial basis of the MLS (GMLS) operators: the monomials y^a of total degree
/// 1 ... Order in Dim variables, in graded order (y_0 ... y_{Dim-1}, then the quadratics, ...).
/// The constant is left out: the fit is of f_j - f_i, so constants are reproduced by construction
/// and every operator's weights sum to zero.
#include "Types.hpp"

namespace Isph {

template <int Dim, int Order> struct MlsBasis {
  static_assert(Dim == 2 || Dim == 3, "MLS operators are defined here for 2D and 3D");
  static_assert(Order >= 1 && Order <= 4, "MLS orders 1 to 4");
  /// C(Order + Dim, Dim) - 1 monomials.
  static constexpr int size = Dim == 2 ? (Order + 1) * (Order + 2) / 2 - 1 : (Order + 1) * (Order + 2) * (Order + 3) / 6 - 1;
  /// Monomials a particle needs at least this many neighbours for (a well-spread neighbourhood).
  static constexpr int minNeighbors() { return size; }

  /// p(q) = y^a(q): each monomial of degree k > 1 is one of degree k - 1 times a variable no lower
  /// than that monomial's last one (the graded order, each monomial once).
  KOKKOS_INLINE_FUNCTION static void evaluate(const double (&y)[Dim], double (&p)[size]) {
    int last[size];
    for (int d = 0; d < Dim; ++d) {
      p[d] = y[d];
      last[d] = d;
    }
    int q = Dim, begin = 0, end = Dim;
    for (int k = 2; k <= Order; ++k) {
      for (int r = begin; r < end; ++r)
        for (int d = last[r]; d < Dim; ++d) {
          p[q] = p[r] * y[d];
          last[q] = d;
          ++q;
        }
      begin = end;
      end = q;
    }
  }
  /// Index of y_d (the gradient's monomials).
  KOKKOS_INLINE_FUNCTION static constexpr int linear(int d) { return d; }
  /// Index of y_d^2 (the Laplacian's): the quadratics y_r y_e, e >= r, follow the linear ones.
  KOKKOS_INLINE_FUNCTION static constexpr int square(int d) {
    int q = Dim;
    for (int r = 0; r < d; ++r) q += Dim - r;
    return q;
  }
};

}  // namespace Isph
