// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Wendland C2 kernel, support 2h: W = C (1 - q/2)^4 (2q + 1), q = r/h.
#include <Kokkos_Core.hpp>

namespace Isph {

template <int Dim> struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3, "Wendland C2 is defined here for 2D and 3D");
  double h;
  double c;      // normalisation C, so that the integral of W over space is one
  double inv_h;  // 1/h and -5 C/h^2: the pair loops multiply, they do not divide
  double d_over_r;

  explicit WendlandC2(double h_)
      : h(h_), c(Dim == 2 ? 7.0 / (4.0 * M_PI * h_ * h_) : 21.0 / (16.0 * M_PI * h_ * h_ * h_)), inv_h(1.0 / h_), d_over_r(-5.0 * c / (h_ * h_)) {}

  KOKKOS_INLINE_FUNCTION double radius() const { return 2.0 * h; }
  KOKKOS_INLINE_FUNCTION double value(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q, a2 = a * a;
    return c * a2 * a2 * (2.0 * q + 1.0);
  }
  /// dW/dr / r = -5 C/h^2 (1 - q/2)^3, finite at r = 0 (every gradient-type pair weight is this
  /// times r): no division.
  KOKKOS_INLINE_FUNCTION double derivativeOverR(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return d_over_r * a * a * a;
  }
  /// dW/dr, zero at r = 0.
  KOKKOS_INLINE_FUNCTION double derivative(double r) const { return derivativeOverR(r) * r; }
};

}  // namespace Isph
