// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The step's health checks as local reductions (src/StepChecks.hpp combines them over
/// ranks): non-finite values, particles that escaped, the fullest neighbourhood, the fastest
/// particle, and the largest difference of two fields.
#include "Box.hpp"
#include "Types.hpp"

namespace Isph {

/// Rows 0 ... n - 1 of v (n x columns) holding a NaN or Inf.
template <class ExecSpace, class View> long long countNonFinite(const ExecSpace& space, int n, const View& v) {
  long long bad = 0;
  const int m = static_cast<int>(v.extent(1));
  Kokkos::parallel_reduce(
      "Isph::FieldChecks::nonFinite", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, long long& a) {
        for (int c = 0; c < m; ++c)
          if (!Kokkos::Experimental::isfinite(v(i, c))) {
            ++a;
            break;
          }
      },
      bad);
  return bad;
}

/// Rows 0 ... n - 1 whose position is not finite, moved more than half a box since x_old, or
/// lies more than half a box outside a non-periodic direction.
template <class ExecSpace, int Dim>
long long countEscaped(const ExecSpace& space, int n, const Box<Dim>& box, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                       const ConstPointView<Dim, typename ExecSpace::memory_space>& x_old) {
  long long bad = 0;
  Kokkos::parallel_reduce(
      "Isph::FieldChecks::escaped", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, long long& a) {
        for (int d = 0; d < Dim; ++d) {
          const double v = x(i, d);
          const bool outside = !box.periodic[d] && (v < box.lo[d] - 0.5 * box.length(d) || v > box.hi[d] + 0.5 * box.length(d));
          if (!Kokkos::Experimental::isfinite(v) || Kokkos::Experimental::fabs(v - x_old(i, d)) > 0.5 * box.length(d) || outside) {
            ++a;
            break;
          }
        }
      },
      bad);
  return bad;
}

/// The longest of rows 0 ... n - 1 of a CSR offset array.
template <class ExecSpace, class Offsets> size_t maxRowLength(const ExecSpace& space, int n, const Offsets& offset) {
  size_t most = 0;
  Kokkos::parallel_reduce(
      "Isph::FieldChecks::rowLength", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, size_t& a) {
        const size_t c = offset(i + 1) - offset(i);
        a = c > a ? c : a;
      },
      Kokkos::Max<size_t>(most));
  return most;
}

/// max_i |u_i|^2 over rows 0 ... n - 1.
template <class ExecSpace, int Dim> double maxSquaredNorm(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& u) {
  double m = 0.0;
  Kokkos::parallel_reduce(
      "Isph::FieldChecks::speed", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        double s = 0.0;
        for (int d = 0; d < Dim; ++d) s += u(i, d) * u(i, d);
        a = Kokkos::Experimental::fmax(a, s);
      },
      Kokkos::Max<double>(m));
  return m;
}

/// max_i |a(i, 0) - b(i, 0)| and max_i |b(i, 0)| over rows 0 ... n - 1 (a reproducibility check).
template <class ExecSpace, class View> Kokkos::pair<double, double> maxDifference(const ExecSpace& space, int n, const View& a, const View& b) {
  double d = 0.0, m = 0.0;
  Kokkos::parallel_reduce(
      "Isph::FieldChecks::difference", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& r) { r = Kokkos::Experimental::fmax(r, Kokkos::Experimental::fabs(a(i, 0) - b(i, 0))); }, Kokkos::Max<double>(d));
  Kokkos::parallel_reduce(
      "Isph::FieldChecks::magnitude", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& r) { r = Kokkos::Experimental::fmax(r, Kokkos::Experimental::fabs(b(i, 0))); }, Kokkos::Max<double>(m));
  return {d, m};
}

}  // namespace Isph
