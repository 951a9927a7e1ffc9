// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The CSR step every two-pass build shares: per-row counts in offset(0 .. n-1) become
/// offsets, offset(n) the total, in place.
#include <Kokkos_Core.hpp>
#include <string>

namespace Isph {

/// offset(i) = sum of the counts of the rows before i, offset(n) = their total (returned).
template <class ExecSpace, class Offsets>
typename Offsets::value_type countsToOffsets(const ExecSpace& space, const std::string& label, const Offsets& offset, int n) {
  using T = typename Offsets::value_type;
  T total = 0;
  Kokkos::parallel_scan(
      label, Kokkos::RangePolicy<ExecSpace>(space, 0, n + 1),
      KOKKOS_LAMBDA(int i, T& sum, bool final) {
        const T c = i < n ? offset(i) : 0;
        if (final) offset(i) = sum;
        sum += c;
      },
      total);
  return total;
}

}  // namespace Isph
