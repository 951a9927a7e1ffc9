// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Wendland C4 kernel, support 2h: W = C (1 - q/2)^6 (35/12 q^2 + 3q + 1), q = r/h.
#include <Kokkos_Core.hpp>

namespace Isph {

template <int Dim> struct WendlandC4 {
  static_assert(Dim == 2 || Dim == 3, "Wendland C4 is defined here for 2D and 3D");
  double h;
  double c;
  double inv_h;  // 1/h and -(14/3) C/h^2: the pair loops multiply, they do not divide
  double d_over_r;

  explicit WendlandC4(double h_)
      : h(h_), c(Dim == 2 ? 9.0 / (4.0 * M_PI * h_ * h_) : 495.0 / (256.0 * M_PI * h_ * h_ * h_)), inv_h(1.0 / h_), d_over_r(-(14.0 / 3.0) * c / (h_ * h_)) {}

  KOKKOS_INLINE_FUNCTION double radius() const { return 2.0 * h; }
  KOKKOS_INLINE_FUNCTION double value(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q, a2 = a * a;
    return c * a2 * a2 * a2 * (35.0 / 12.0 * q * q + 3.0 * q + 1.0);
  }
  /// dW/dr / r = -(14/3) C/h^2 (1 + 5q/2) (1 - q/2)^5, finite at r = 0: no division.
  KOKKOS_INLINE_FUNCTION double derivativeOverR(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q, a2 = a * a;
    return d_over_r * (1.0 + 2.5 * q) * a2 * a2 * a;
  }
  /// dW/dr, zero at r = 0.
  KOKKOS_INLINE_FUNCTION double derivative(double r) const { return derivativeOverR(r) * r; }
};

}  // namespace Isph
