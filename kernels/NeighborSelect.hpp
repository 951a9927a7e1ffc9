// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The pairs within the kernel support, selected from a Verlet (skin) list: every step,
/// from the candidates found at the last rebuild, keep the entries with r^2 < radius^2 (the
/// point itself included), in the candidates' order, into buffers sized at the rebuild. The
/// operators and the matrices then carry no pair whose kernel weight is zero, so the skin costs
/// one streaming pass per step instead of (1 + skin / support)^Dim times the pairs everywhere.
#include "NeighborList.hpp"

namespace Isph {

/// Storage for a selected list, kept from step to step: allocated when the row count changes
/// (a rebuild) or the pairs outgrow it (then with a sixteenth to spare), not every step.
template <class MemSpace> struct SelectedList {
  Kokkos::View<size_t*, MemSpace> offset;  ///< n_rows + 1
  Kokkos::View<int*, MemSpace> index;      ///< room for the pairs
  Kokkos::View<int*, MemSpace> count;      ///< per row, scratch

  void allocateRows(int n_rows) {
    if (static_cast<int>(offset.extent(0)) == n_rows + 1) return;
    offset = Kokkos::View<size_t*, MemSpace>("Isph::NeighborSelect::offset", n_rows + 1);
    count = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::NeighborSelect::count"), n_rows);
  }
  void reserve(size_t pairs) {
    if (index.extent(0) < pairs)
      index = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::NeighborSelect::index"), pairs + pairs / 16);
  }
};

/// The entries of `candidates` closer than `radius` at the positions x (rows first, then
/// ghosts), as a NeighborList over `store`'s buffers.
template <class ExecSpace, int Dim>
NeighborList<typename ExecSpace::memory_space> selectNeighbors(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                                               const NeighborList<typename ExecSpace::memory_space>& candidates, double radius,
                                                               SelectedList<typename ExecSpace::memory_space>& store) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const int n = candidates.n_rows;
  store.allocateRows(n);
  const auto coff = candidates.offset;
  const auto cidx = candidates.index;
  const auto offset = store.offset;
  const auto count = store.count;
  const double r2max = radius * radius;
  auto inside = KOKKOS_LAMBDA(int i, int j) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double e = x(i, d) - x(j, d);
      r2 += e * e;
    }
    return r2 < r2max;
  };
  Kokkos::parallel_for(
      "Isph::NeighborSelect::count", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        int c = 0;
        for (size_t k = coff(i); k < coff(i + 1); ++k) c += inside(i, cidx(k)) ? 1 : 0;
        count(i) = c;
      });
  size_t total = 0;
  Kokkos::parallel_scan(
      "Isph::NeighborSelect::scan", Policy(space, 0, n + 1),
      KOKKOS_LAMBDA(int i, size_t& sum, bool final) {
        if (final) offset(i) = sum;
        if (i < n) sum += count(i);
      },
      total);
  store.reserve(total);
  const auto index = store.index;
  Kokkos::parallel_for(
      "Isph::NeighborSelect::fill", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        size_t p = offset(i);
        const size_t last = offset(i + 1);
        for (size_t k = coff(i); k < coff(i + 1); ++k) {  // no branch on inside(): see NeighborList
          const int j = cidx(k);
          if (p < last) index(p) = j;
          p += inside(i, j) ? 1 : 0;
        }
      });
  NeighborList<typename ExecSpace::memory_space> list;
  list.n_rows = n;
  list.offset = offset;
  list.index = Kokkos::subview(index, Kokkos::make_pair(size_t(0), total));
  return list;
}

}  // namespace Isph
