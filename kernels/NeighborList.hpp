// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Full neighbour list in CSR form: for each of the first n_rows points, every point
/// (itself included) closer than the cutoff, rows sorted by neighbour index. size_t offsets, as
/// Tpetra's local graph wants them, so a row of this list is a row of the implicit matrices.
#include "CellList.hpp"

namespace Isph {

template <class MemSpace> struct NeighborList {
  Kokkos::View<size_t*, MemSpace> offset;  ///< n_rows + 1
  Kokkos::View<int*, MemSpace> index;      ///< neighbour indices, sorted within each row
  int n_rows = 0;
  size_t numPairs() const { return index.extent(0); }
};

namespace Detail {
/// Calls f(j) for every point j in the cells around point i's cell.
template <int Dim, class MemSpace, class F>
KOKKOS_INLINE_FUNCTION void forStencil(const CellGrid<Dim>& g, const Kokkos::View<int*, MemSpace>& offset, const Kokkos::View<int*, MemSpace>& points,
                                       const int c[Dim], const F& f) {
  constexpr int nstencil = Dim == 2 ? 9 : 27;
  for (int s = 0; s < nstencil; ++s) {
    int cc[Dim];
    bool inside = true;
    int code = s;
    for (int d = 0; d < Dim; ++d) {
      cc[d] = c[d] + code % 3 - 1;
      code /= 3;
      inside = inside && cc[d] >= 0 && cc[d] < g.n[d];
    }
    if (!inside) continue;
    const int k = g.cellIndex(cc);
    for (int p = offset(k); p < offset(k + 1); ++p) f(points(p));
  }
}
}  // namespace Detail

/// Neighbours of the first n_rows of the n points x, within `cutoff` (r^2 < cutoff^2).
template <class ExecSpace, int Dim>
NeighborList<typename ExecSpace::memory_space> buildNeighborList(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                                                 int n_rows, int n, double cutoff) {
  using Mem = typename ExecSpace::memory_space;
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const auto cells = buildCellList(space, x, n, cutoff);
  const auto grid = cells.grid;
  const auto coff = cells.cell_offset;
  const auto cpts = cells.cell_points;
  const double cut2 = cutoff * cutoff;

  NeighborList<Mem> list;
  list.n_rows = n_rows;
  list.offset = Kokkos::View<size_t*, Mem>(Kokkos::view_alloc(space, "Isph::NeighborList::offset"), n_rows + 1);
  auto offset = list.offset;
  auto visit = KOKKOS_LAMBDA(int i, auto&& f) {
    int c[Dim];
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) {
      xi[d] = x(i, d);
      c[d] = grid.cellCoord(xi[d], d);
    }
    Detail::forStencil<Dim, Mem>(grid, coff, cpts, c, [&](int j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double e = xi[d] - x(j, d);
        r2 += e * e;
      }
      if (r2 < cut2) f(j);
    });
  };
  Kokkos::parallel_for(
      "Isph::NeighborList::count", Policy(space, 0, n_rows), KOKKOS_LAMBDA(int i) {
        size_t count = 0;
        visit(i, [&](int) { ++count; });
        offset(i) = count;
      });
  size_t total = 0;
  Kokkos::parallel_scan(
      "Isph::NeighborList::scan", Policy(space, 0, n_rows + 1),
      KOKKOS_LAMBDA(int i, size_t& sum, bool final) {
        const size_t c = i < n_rows ? offset(i) : 0;
        if (final) offset(i) = sum;
        sum += c;
      },
      total);
  list.index = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::NeighborList::index"), total);
  auto index = list.index;
  Kokkos::parallel_for(
      "Isph::NeighborList::fill", Policy(space, 0, n_rows), KOKKOS_LAMBDA(int i) {
        const size_t begin = offset(i);
        size_t end = begin;
        visit(i, [&](int j) {
          // insertion sort as we go: rows are short (tens of entries)
          size_t k = end++;
          while (k > begin && index(k - 1) > j) {
            index(k) = index(k - 1);
            --k;
          }
          index(k) = j;
        });
      });
  return list;
}

}  // namespace Isph
