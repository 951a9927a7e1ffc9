// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Uniform cell list over the bounding box of a point set, built by Kokkos kernels
/// (bound, bin, count, scan, fill), with a copy of the positions in cell order. Cells are at
/// least half the cutoff wide, so every pair closer than the cutoff lies within
/// cells_per_cutoff = 2 cells along each axis: a point's stencil of 5^Dim half-cutoff cells holds
/// (5/2)^3 = 15.6 cutoff volumes in 3D instead of 27 (the search prunes it further to the cells
/// the sphere reaches, NeighborList.hpp), and a row of cells along x is one contiguous range of
/// the cell-ordered points.
#include "Types.hpp"
#include <string>

namespace Isph {

/// Cells per cutoff: at most 2 * cells_per_cutoff + 1 cells along an axis are within the
/// cutoff of a point.
constexpr int cells_per_cutoff = 2;

template <int Dim> struct CellGrid {
  double lo[Dim];
  double inv_size[Dim];
  double size[Dim];  ///< the cells' width along each axis (the grid's extent if one cell)
  int n[Dim];

  KOKKOS_INLINE_FUNCTION int cellCoord(double x, int d) const {
    const int c = static_cast<int>((x - lo[d]) * inv_size[d]);
    return c < 0 ? 0 : (c >= n[d] ? n[d] - 1 : c);
  }
  KOKKOS_INLINE_FUNCTION int cellIndex(const int c[Dim]) const {
    int k = c[Dim - 1];
    for (int d = Dim - 2; d >= 0; --d) k = k * n[d] + c[d];
    return k;
  }
  int numCells() const {
    long long k = 1;
    for (int d = 0; d < Dim; ++d) k *= n[d];
    return static_cast<int>(k);
  }
};

template <int Dim, class MemSpace> struct CellList {
  CellGrid<Dim> grid;
  Kokkos::View<int*, MemSpace> cell_offset;  ///< numCells + 1 (storage may be longer)
  Kokkos::View<int*, MemSpace> cell_points;  ///< point indices, grouped by cell, ascending within a cell
  /// the points' positions in that order, one array per direction: a range of candidates is
  /// three unit-stride streams, which the distance tests vectorise over
  Kokkos::View<double* [Dim], Kokkos::LayoutLeft, MemSpace> cell_x;
  Kokkos::View<int*, MemSpace> cell_of;  ///< scratch: each point's cell
  Kokkos::View<int*, MemSpace> cursor;   ///< scratch: per cell, the next free slot
};

namespace Detail {
/// v with at least `size` entries: kept if long enough, else a new one with a sixteenth to spare
/// (so that storage kept from call to call settles and stops allocating).
template <class View> void ensureLength(View& v, const char* label, size_t size) {
  if (v.extent(0) < size) v = View(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), size + size / 16);
}

/// The grid: cells at least cutoff / cells_per_cutoff wide over [lo, hi], coarsened if the set
/// is so sparse that cells would outnumber the points.
template <int Dim> CellGrid<Dim> cellGrid(const double* lo, const double* hi, int n, double cutoff) {
  CellGrid<Dim> g;
  // cells a little wider than the cutoff, so that rounding in the binning cannot split a pair
  // across non-adjacent cells
  double size = cutoff / cells_per_cutoff * (1.0 + 1e-9);
  for (;;) {
    long long cells = 1;
    for (int d = 0; d < Dim; ++d) {
      const double extent = hi[d] - lo[d];
      g.n[d] = extent > size ? static_cast<int>(extent / size) : 1;
      cells *= g.n[d];
    }
    if (cells <= 8LL * n + 64) break;
    size *= 2.0;
  }
  for (int d = 0; d < Dim; ++d) {
    g.lo[d] = lo[d];
    const double extent = hi[d] - lo[d];
    g.inv_size[d] = g.n[d] > 1 ? g.n[d] / extent : 0.0;
    g.size[d] = g.n[d] > 1 ? extent / g.n[d] : extent;
  }
  return g;
}
}  // namespace Detail

/// Bins the first n points of x into `list`, reusing its storage (allocating only when the
/// points or cells outgrow it). Deterministic: the points of a cell are in ascending order
/// whatever the thread count.
template <class ExecSpace, int Dim>
void binPoints(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int n, double cutoff,
               CellList<Dim, typename ExecSpace::memory_space>& list) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  // bounding box, one min and one max reduction per direction (deterministic)
  double lo[Dim], hi[Dim];
  for (int d = 0; d < Dim; ++d) {
    lo[d] = 0.0;
    hi[d] = 0.0;
    if (n == 0) continue;
    Kokkos::parallel_reduce(
        "Isph::CellList::bounds", Policy(space, 0, n),
        KOKKOS_LAMBDA(int i, double& m) {
          if (x(i, d) < m) m = x(i, d);
        },
        Kokkos::Min<double>(lo[d]));
    Kokkos::parallel_reduce(
        "Isph::CellList::bounds", Policy(space, 0, n),
        KOKKOS_LAMBDA(int i, double& m) {
          if (x(i, d) > m) m = x(i, d);
        },
        Kokkos::Max<double>(hi[d]));
  }
  list.grid = Detail::cellGrid<Dim>(lo, hi, n, cutoff);
  const CellGrid<Dim> grid = list.grid;
  const int ncell = grid.numCells();
  Detail::ensureLength(list.cell_offset, "Isph::CellList::offset", ncell + 1);
  Detail::ensureLength(list.cursor, "Isph::CellList::cursor", ncell);
  Detail::ensureLength(list.cell_points, "Isph::CellList::points", n);
  Detail::ensureLength(list.cell_of, "Isph::CellList::cellOf", n);
  if (list.cell_x.extent(0) < static_cast<size_t>(n))
    list.cell_x = decltype(list.cell_x)(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::CellList::x"), n + n / 16);
  const auto offset = list.cell_offset;
  const auto cursor = list.cursor;
  const auto points = list.cell_points;
  const auto cell_of = list.cell_of;
  Kokkos::parallel_for(
      "Isph::CellList::clear", Policy(space, 0, ncell + 1), KOKKOS_LAMBDA(int k) { offset(k) = 0; });
  Kokkos::parallel_for(
      "Isph::CellList::bin", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        int c[Dim];
        for (int d = 0; d < Dim; ++d) c[d] = grid.cellCoord(x(i, d), d);
        const int k = grid.cellIndex(c);
        cell_of(i) = k;
        Kokkos::atomic_increment(&offset(k));
      });
  Kokkos::parallel_scan(
      "Isph::CellList::scan", Policy(space, 0, ncell + 1), KOKKOS_LAMBDA(int k, int& sum, bool final) {
        const int c = k < ncell ? offset(k) : 0;
        if (final) {
          offset(k) = sum;
          if (k < ncell) cursor(k) = sum;
        }
        sum += c;
      });
  Kokkos::parallel_for(
      "Isph::CellList::fill", Policy(space, 0, n), KOKKOS_LAMBDA(int i) { points(Kokkos::atomic_fetch_add(&cursor(cell_of(i)), 1)) = i; });
  Kokkos::parallel_for(  // a cell holds a few points: insertion sort puts them back in order
      "Isph::CellList::order", Policy(space, 0, ncell), KOKKOS_LAMBDA(int k) {
        for (int a = offset(k) + 1; a < offset(k + 1); ++a) {
          const int v = points(a);
          int b = a;
          for (; b > offset(k) && points(b - 1) > v; --b) points(b) = points(b - 1);
          points(b) = v;
        }
      });
  const auto cx = list.cell_x;
  Kokkos::parallel_for(
      "Isph::CellList::positions", Policy(space, 0, n), KOKKOS_LAMBDA(int p) {
        for (int d = 0; d < Dim; ++d) cx(p, d) = x(points(p), d);
      });
}

/// The cell list of the first n points of x, in storage of its own.
template <class ExecSpace, int Dim>
CellList<Dim, typename ExecSpace::memory_space> buildCellList(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int n,
                                                              double cutoff) {
  CellList<Dim, typename ExecSpace::memory_space> list;
  binPoints(space, x, n, cutoff, list);
  return list;
}

}  // namespace Isph
