// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Uniform cell list over the bounding box of a point set, built by Kokkos kernels
/// (bound, bin, count, scan, fill), with a copy of the positions in cell order. Cells are at
/// least cutoff / cells_per_cutoff wide, so every pair closer than the cutoff lies within
/// `reach` cells along each axis; half-cutoff cells (the default) look at (5/2)^3 = 15.6 cutoff
/// volumes around a point in 3D instead of 27, and a row of cells along x is one contiguous
/// range of the cell-ordered points.
#include "Types.hpp"

namespace Isph {

template <int Dim> struct CellGrid {
  double lo[Dim];
  double inv_size[Dim];
  int n[Dim];
  int reach = 1;  ///< cells to search on each side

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
  Kokkos::View<int*, MemSpace> cell_offset;  ///< numCells + 1
  Kokkos::View<int*, MemSpace> cell_points;  ///< point indices, grouped by cell
  PointView<Dim, MemSpace> cell_x;           ///< the points' positions in that order
};

namespace Detail {
template <int Dim> struct BoundsReducer { double lo[Dim], hi[Dim]; };
}  // namespace Detail

/// Builds the cell list of the first n points of x.
template <class ExecSpace, int Dim>
CellList<Dim, typename ExecSpace::memory_space> buildCellList(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int n,
                                                              double cutoff, int cells_per_cutoff = 2) {
  using Mem = typename ExecSpace::memory_space;
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  CellList<Dim, Mem> list;
  CellGrid<Dim>& g = list.grid;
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
  // cells a little wider than the cutoff, so that rounding in the binning cannot split a pair
  // across non-adjacent cells; coarsen if the set is so sparse that cells would outnumber points
  double size = cutoff / cells_per_cutoff * (1.0 + 1e-9);
  g.reach = cells_per_cutoff;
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
  }
  const int ncell = g.numCells();
  list.cell_offset = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, "Isph::CellList::offset"), ncell + 1);
  list.cell_points = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::CellList::points"), n);
  Kokkos::View<int*, Mem> cell_of(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::CellList::cellOf"), n);
  auto offset = list.cell_offset;
  auto points = list.cell_points;
  const CellGrid<Dim> grid = g;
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
        if (final) offset(k) = sum;
        sum += c;
      });
  Kokkos::View<int*, Mem> fill(Kokkos::view_alloc(space, "Isph::CellList::fillCount"), ncell);
  Kokkos::parallel_for(
      "Isph::CellList::fill", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        const int k = cell_of(i);
        points(offset(k) + Kokkos::atomic_fetch_add(&fill(k), 1)) = i;
      });
  list.cell_x = PointView<Dim, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::CellList::x"), n);
  const auto cx = list.cell_x;
  Kokkos::parallel_for(
      "Isph::CellList::positions", Policy(space, 0, n), KOKKOS_LAMBDA(int p) {
        for (int d = 0; d < Dim; ++d) cx(p, d) = x(points(p), d);
      });
  return list;
}

}  // namespace Isph
