// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Kokkos sum reduction over a struct of named doubles: FieldSums<T> adds T's fields
/// element-wise, so a reduction of several sums needs only the struct of its fields.
#include <Kokkos_Core.hpp>
#include <type_traits>

namespace Isph {

template <class T> struct FieldSums : T {
  static_assert(std::is_standard_layout<T>::value && sizeof(T) % sizeof(double) == 0, "T must hold doubles only");
  static constexpr int n = sizeof(T) / sizeof(double);
  KOKKOS_INLINE_FUNCTION FieldSums& operator+=(const FieldSums& o) {
    double* a = reinterpret_cast<double*>(static_cast<T*>(this));
    const double* b = reinterpret_cast<const double*>(static_cast<const T*>(&o));
    for (int k = 0; k < n; ++k) a[k] += b[k];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile FieldSums& o) volatile {
    volatile double* a = reinterpret_cast<volatile double*>(static_cast<volatile T*>(this));
    const volatile double* b = reinterpret_cast<const volatile double*>(static_cast<const volatile T*>(&o));
    for (int k = 0; k < n; ++k) a[k] += b[k];
  }
};

}  // namespace Isph

template <class T> struct Kokkos::reduction_identity<Isph::FieldSums<T>> {
  KOKKOS_FORCEINLINE_FUNCTION static Isph::FieldSums<T> sum() { return {}; }
};
