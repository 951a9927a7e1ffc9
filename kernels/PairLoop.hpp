// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The inner loop every operator shares: the neighbours j != i of row i, with r_ij = x_i - x_j.
#include "NeighborList.hpp"

namespace Isph {

/// What an operator needs to walk the pairs of its rows.
template <int Dim, class MemSpace> struct Neighborhood {
  ConstPointView<Dim, MemSpace> x;  ///< rows first, then ghosts
  Kokkos::View<const size_t*, MemSpace> offset;
  Kokkos::View<const int*, MemSpace> index;
  int n_rows = 0;

  Neighborhood() = default;
  Neighborhood(const ConstPointView<Dim, MemSpace>& x_, const NeighborList<MemSpace>& list)
      : x(x_), offset(list.offset), index(list.index), n_rows(list.n_rows) {}

  /// f(k, j, r[Dim], |r|) for each entry k of row i with |r_ij| > 0 (coincident points carry no direction).
  template <class F> KOKKOS_INLINE_FUNCTION void forPairs(int i, const F& f) const {
    for (size_t k = offset(i); k < offset(i + 1); ++k) {
      const int j = index(k);
      double r[Dim], r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        r[d] = x(i, d) - x(j, d);
        r2 += r[d] * r[d];
      }
      if (r2 > 0.0) f(k, j, r, Math::sqrt(r2));
    }
  }
};

}  // namespace Isph
