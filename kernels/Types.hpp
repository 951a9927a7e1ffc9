// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief View aliases shared by every kernel. kernels/ depends on Kokkos only.
#include <Kokkos_Core.hpp>
#include <cstddef>

namespace Isph {

template <int Dim, class MemSpace> using PointView = Kokkos::View<double* [Dim], MemSpace>;
template <int Dim, class MemSpace> using ConstPointView = Kokkos::View<const double* [Dim], MemSpace>;
template <class MemSpace> using ScalarView = Kokkos::View<double*, MemSpace>;
template <class MemSpace> using ConstScalarView = Kokkos::View<const double*, MemSpace>;
/// n x columns in Tpetra::MultiVector's layout (the solvers' right-hand sides and solutions).
template <class MemSpace> using MultiColumnView = Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace>;
template <int Dim, class MemSpace> using TensorView = Kokkos::View<double* [Dim][Dim], MemSpace>;
template <int Dim, class MemSpace> using ConstTensorView = Kokkos::View<const double* [Dim][Dim], MemSpace>;

namespace Detail {
template <class T> struct Identity { using type = T; };
}  // namespace Detail
/// A Kokkos::Array argument whose size follows the other arguments' Dim (not deduced from it,
/// since Kokkos::Array's size is a size_t).
template <class T, int Dim> using ArrayArg = typename Detail::Identity<Kokkos::Array<T, Dim>>::type;

/// Math in kernels: Kokkos 3.4 keeps it in Kokkos::Experimental (Kokkos 4 moved it to Kokkos).
namespace Math {
KOKKOS_INLINE_FUNCTION double sqrt(double x) {
  return Kokkos::Experimental::sqrt(x);
}
KOKKOS_INLINE_FUNCTION double abs(double x) {
  return Kokkos::Experimental::fabs(x);
}
KOKKOS_INLINE_FUNCTION double max(double a, double b) {
  return Kokkos::Experimental::fmax(a, b);
}
KOKKOS_INLINE_FUNCTION double sinh(double x) {
  return Kokkos::Experimental::sinh(x);
}
KOKKOS_INLINE_FUNCTION double cos(double x) {
  return Kokkos::Experimental::cos(x);
}
KOKKOS_INLINE_FUNCTION double sin(double x) {
  return Kokkos::Experimental::sin(x);
}
KOKKOS_INLINE_FUNCTION double cosh(double x) {
  return Kokkos::Experimental::cosh(x);
}
}  // namespace Math

/// Dim x Dim symmetric tensors have this many independent entries (3 in 2D, 6 in 3D).
template <int Dim> constexpr int symSize() {
  return Dim * (Dim + 1) / 2;
}

}  // namespace Isph
