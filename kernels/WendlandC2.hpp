// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Wendland C2 kernel, support 2h: W = C (1 - q/2)^4 (2q + 1), q = r/h.
#include <Kokkos_Core.hpp>

namespace Isph {

template <int Dim> struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3, "Wendland C2 is defined here for 2D and 3D");
  double h;
  double c;  // normalisation C, so that the integral of W over space is one

  explicit WendlandC2(double h_) : h(h_), c(Dim == 2 ? 7.0 / (4.0 * M_PI * h_ * h_) : 21.0 / (16.0 * M_PI * h_ * h_ * h_)) {}

  KOKKOS_INLINE_FUNCTION double radius() const { return 2.0 * h; }
  KOKKOS_INLINE_FUNCTION double value(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q, a2 = a * a;
    return c * a2 * a2 * (2.0 * q + 1.0);
  }
  /// dW/dr. Zero at r = 0, so dW/dr / r stays finite for coincident points.
  KOKKOS_INLINE_FUNCTION double derivative(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return -5.0 * q * c / h * a * a * a;
  }
};

}  // namespace Isph
