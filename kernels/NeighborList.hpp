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
/// Calls f(begin, end) for each range of cell-ordered points around cell c: one range per row of
/// cells along x (consecutive cells there are consecutive in the cell order).
template <int Dim, class MemSpace, class F>
KOKKOS_INLINE_FUNCTION void forStencilRanges(const CellGrid<Dim>& g, const Kokkos::View<int*, MemSpace>& offset, const int c[Dim], const F& f) {
  const int R = g.reach, side = 2 * R + 1;
  int rows = 1;
  for (int d = 1; d < Dim; ++d) rows *= side;
  const int x0 = c[0] - R < 0 ? 0 : c[0] - R, x1 = c[0] + R >= g.n[0] ? g.n[0] - 1 : c[0] + R;
  for (int s = 0; s < rows; ++s) {
    int lo[Dim], hi[Dim];
    lo[0] = x0;
    hi[0] = x1;
    bool inside = true;
    int code = s;
    for (int d = 1; d < Dim; ++d) {
      lo[d] = hi[d] = c[d] + code % side - R;
      code /= side;
      inside = inside && lo[d] >= 0 && lo[d] < g.n[d];
    }
    if (inside) f(offset(g.cellIndex(lo)), offset(g.cellIndex(hi) + 1));
  }
}

/// Sorts v[begin, end) ascending: Shell sort with Ciura's gaps, in place and without recursion
/// (a row of a few hundred entries, gathered cell by cell, is far from sorted: insertion sort
/// alone costs its length squared).
template <class View> KOKKOS_INLINE_FUNCTION void shellSort(const View& v, size_t begin, size_t end) {
  constexpr int gaps[8] = {701, 301, 132, 57, 23, 10, 4, 1};
  const size_t n = end - begin;
  for (int g = 0; g < 8; ++g) {
    const size_t gap = gaps[g];
    for (size_t k = gap; k < n; ++k) {
      const auto t = v(begin + k);
      size_t p = k;
      for (; p >= gap && v(begin + p - gap) > t; p -= gap) v(begin + p) = v(begin + p - gap);
      v(begin + p) = t;
    }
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
  const auto cx = cells.cell_x;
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
    Detail::forStencilRanges<Dim, Mem>(grid, coff, c, [&](int begin, int end) {
      for (int p = begin; p < end; ++p) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double e = xi[d] - cx(p, d);
          r2 += e * e;
        }
        if (r2 < cut2) f(cpts(p));
      }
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
        visit(i, [&](int j) { index(end++) = j; });
        Detail::shellSort(index, begin, end);
      });
  return list;
}

}  // namespace Isph
