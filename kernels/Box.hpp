// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The simulation box: bounds and which directions are periodic.
#include <Kokkos_Core.hpp>

namespace Isph {

template <int Dim> struct Box {
  double lo[Dim];
  double hi[Dim];
  bool periodic[Dim];

  KOKKOS_INLINE_FUNCTION double length(int d) const { return hi[d] - lo[d]; }

  /// The fully periodic cube [lo, hi]^Dim.
  static Box periodicCube(double lo_, double hi_) {
    Box b;
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] = lo_;
      b.hi[d] = hi_;
      b.periodic[d] = true;
    }
    return b;
  }

  /// A periodic image shift is a vector in {-1,0,1}^Dim (in box lengths), coded as a base-3
  /// number whose digit d is (component d + 1); the zero shift is code (3^Dim - 1) / 2.
  static constexpr int numShifts() { return Dim == 2 ? 9 : 27; }
  static constexpr int zeroShift() { return (numShifts() - 1) / 2; }
  KOKKOS_INLINE_FUNCTION static int shiftComponent(int code, int d) {
    for (int k = 0; k < d; ++k) code /= 3;
    return code % 3 - 1;
  }
  /// True if the shift only moves along periodic directions.
  KOKKOS_INLINE_FUNCTION bool shiftAllowed(int code) const {
    for (int d = 0; d < Dim; ++d)
      if (!periodic[d] && shiftComponent(code, d) != 0) return false;
    return true;
  }
  /// Component d of x shifted by the image `code`.
  KOKKOS_INLINE_FUNCTION double shifted(double x, int code, int d) const { return x + shiftComponent(code, d) * length(d); }
};

/// m in every direction (lattice sizes of cubes).
template <int Dim> Kokkos::Array<int, Dim> uniformCounts(int m) {
  Kokkos::Array<int, Dim> a;
  for (int d = 0; d < Dim; ++d) a[d] = m;
  return a;
}

}  // namespace Isph
