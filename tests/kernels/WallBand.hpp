// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A wall band across the periodic test lattice, for the two fluids' wall tests.
#include "Discretization.hpp"

namespace IsphTest {

/// A wall below y = 0.2 of the periodic lattice (kind 1, normals +y), the fluid above it.
template <class Space>
Kokkos::View<int*, typename Space::memory_space> wallBand(const Discretization<Space, 2>& d, Isph::PointView<2, typename Space::memory_space>& normal) {
  using Mem = typename Space::memory_space;
  Kokkos::View<int*, Mem> kind("Isph::Test::kind", d.total);
  normal = Isph::PointView<2, Mem>("Isph::Test::normal", d.total);
  auto hk = Kokkos::create_mirror_view(kind);
  auto hn = Kokkos::create_mirror_view(normal);
  const auto x = d.hostPositions();
  for (int i = 0; i < d.total; ++i) {
    hk(i) = x(i, 1) < 0.2 ? 1 : 0;
    hn(i, 0) = 0.0;
    hn(i, 1) = hk(i) == 1 ? 1.0 : 0.0;
  }
  Kokkos::deep_copy(kind, hk);
  Kokkos::deep_copy(normal, hn);
  return kind;
}

}  // namespace IsphTest
