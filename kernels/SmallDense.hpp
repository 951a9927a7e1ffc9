// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Tiny dense linear algebra in registers, for per-particle correction tensors.
#include "Types.hpp"

namespace Isph {

/// Solves A x = b in place (A is N x N, row-major) by Gaussian elimination with partial
/// pivoting. Returns false, leaving b unspecified, if a pivot is below `tiny` times the
/// largest entry: the neighbourhood is too sparse to define the tensor.
template <int N> KOKKOS_INLINE_FUNCTION bool solveDense(double (&a)[N][N], double (&b)[N], double tiny = 1e-13) {
  double scale = 0.0;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) scale = Math::max(scale, Math::abs(a[r][c]));
  if (!(scale > 0.0)) return false;
  for (int col = 0; col < N; ++col) {
    int p = col;
    for (int r = col + 1; r < N; ++r)
      if (Math::abs(a[r][col]) > Math::abs(a[p][col])) p = r;
    if (!(Math::abs(a[p][col]) > tiny * scale)) return false;
    if (p != col) {
      for (int c = 0; c < N; ++c) {
        const double t = a[col][c];
        a[col][c] = a[p][c];
        a[p][c] = t;
      }
      const double t = b[col];
      b[col] = b[p];
      b[p] = t;
    }
    for (int r = col + 1; r < N; ++r) {
      const double m = a[r][col] / a[col][col];
      for (int c = col; c < N; ++c) a[r][c] -= m * a[col][c];
      b[r] -= m * b[col];
    }
  }
  for (int r = N - 1; r >= 0; --r) {
    double s = b[r];
    for (int c = r + 1; c < N; ++c) s -= a[r][c] * b[c];
    b[r] = s / a[r][r];
  }
  return true;
}

/// Inverse of an N x N matrix, column by column; false if singular (inv is then zero).
template <int N> KOKKOS_INLINE_FUNCTION bool invertDense(const double (&a)[N][N], double (&inv)[N][N]) {
  for (int c = 0; c < N; ++c) {
    double m[N][N], e[N];
    for (int r = 0; r < N; ++r) {
      for (int k = 0; k < N; ++k) m[r][k] = a[r][k];
      e[r] = r == c ? 1.0 : 0.0;
    }
    if (!solveDense<N>(m, e)) {
      for (int r = 0; r < N; ++r)
        for (int k = 0; k < N; ++k) inv[r][k] = 0.0;
      return false;
    }
    for (int r = 0; r < N; ++r) inv[r][c] = e[r];
  }
  return true;
}

/// Cholesky factor of the symmetric positive definite N x N matrix a: its lower triangle is read
/// and overwritten with L (a = L L^T). False if a pivot falls below `tiny` times the largest
/// diagonal entry: a (nearly) singular matrix, e.g. the moments of too few or badly spread points.
template <int N> KOKKOS_INLINE_FUNCTION bool choleskyFactor(double (&a)[N][N], double tiny) {
  double scale = 0.0;
  for (int r = 0; r < N; ++r) scale = Math::max(scale, a[r][r]);
  if (!(scale > 0.0)) return false;
  for (int c = 0; c < N; ++c) {
    double s = a[c][c];
    for (int k = 0; k < c; ++k) s -= a[c][k] * a[c][k];
    if (!(s > tiny * scale)) return false;
    a[c][c] = Math::sqrt(s);
    const double inv = 1.0 / a[c][c];
    for (int r = c + 1; r < N; ++r) {
      double t = a[r][c];
      for (int k = 0; k < c; ++k) t -= a[r][k] * a[c][k];
      a[r][c] = t * inv;
    }
  }
  return true;
}

/// Solves L L^T x = b in place, L from choleskyFactor.
template <int N> KOKKOS_INLINE_FUNCTION void choleskySolve(const double (&l)[N][N], double (&b)[N]) {
  for (int r = 0; r < N; ++r) {
    double s = b[r];
    for (int k = 0; k < r; ++k) s -= l[r][k] * b[k];
    b[r] = s / l[r][r];
  }
  for (int r = N - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < N; ++k) s -= l[k][r] * b[k];
    b[r] = s / l[r][r];
  }
}

/// Index pairs (m, n), m <= n, of the independent entries of a symmetric Dim x Dim tensor.
template <int Dim> KOKKOS_INLINE_FUNCTION void symPair(int p, int& m, int& n) {
  if (Dim == 2) {
    constexpr int mm[3] = {0, 0, 1}, nn[3] = {0, 1, 1};
    m = mm[p];
    n = nn[p];
  } else {
    constexpr int mm[6] = {0, 0, 0, 1, 1, 2}, nn[6] = {0, 1, 2, 1, 2, 2};
    m = mm[p];
    n = nn[p];
  }
}

}  // namespace Isph
