// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Full neighbour list in CSR form: for each of the first n_rows points, every point
/// (itself included) closer than the cutoff, rows sorted by neighbour index (or by a key: the
/// matrix column). size_t offsets, as
/// Tpetra's local graph wants them, so a row of this list is a row of the implicit matrices.
#include "CellList.hpp"
#include "CountsToOffsets.hpp"
#include <type_traits>

namespace Isph {

template <class MemSpace> struct NeighborList {
  Kokkos::View<size_t*, MemSpace> offset;  ///< n_rows + 1
  Kokkos::View<int*, MemSpace> index;      ///< neighbour indices, sorted within each row
  int n_rows = 0;
  size_t numPairs() const { return index.extent(0); }
};

namespace Detail {
/// Calls f(begin, end) for each range of cell-ordered points that can hold a point within
/// `cutoff` of xi: one range per row of cells along x (consecutive cells there are consecutive in
/// the cell order), rows in cell order. A row whose cells are all further than the cutoff (across
/// x) is skipped, and a row's range spans only its cells that the sphere reaches: in 3D with
/// half-cutoff cells that leaves 2.5 candidates per point within the cutoff instead of 3.7 (the
/// whole stencil), the same points in the same order. An f that returns bool stops the visit by
/// returning true.
template <int Dim, class MemSpace, class F>
KOKKOS_INLINE_FUNCTION void forStencilRanges(const CellGrid<Dim>& g, const Kokkos::View<int*, MemSpace>& offset, const double xi[Dim], double cutoff,
                                             const F& f) {
  constexpr int span = 2 * cells_per_cutoff + 1;  // cells along an axis within the cutoff
  // pad: never a cell too few (rounding); below the cells' own margin over half the cutoff
  // (CellList.hpp), so that the padded reach still spans at most `span` cells
  const double pad = 2.5e-10 * cutoff, cut2 = cutoff * cutoff;
  int lo[Dim], hi[Dim], c[Dim];
  double e2[Dim][span];  // squared distance from xi to the cells lo[d] ... hi[d] along axis d
  for (int d = 0; d < Dim; ++d) {
    lo[d] = g.cellCoord(xi[d] - cutoff - pad, d);
    const int top = g.cellCoord(xi[d] + cutoff + pad, d);
    hi[d] = top < lo[d] + span - 1 ? top : lo[d] + span - 1;
    for (int k = 0; k < span; ++k) {
      const double a = g.lo[d] + (lo[d] + k) * g.size[d] - pad, b = a + g.size[d] + 2.0 * pad;
      const double e = g.n[d] == 1 ? 0.0 : (xi[d] < a ? a - xi[d] : (xi[d] > b ? xi[d] - b : 0.0));
      e2[d][k] = lo[d] + k <= hi[d] ? e * e : cut2;
    }
    c[d] = lo[d];
  }
  const int m = g.cellCoord(xi[0], 0) - lo[0];  // xi's cell along x (clamped to the grid)
  for (;;) {
    double across = 0.0;
    for (int d = 1; d < Dim; ++d) across += e2[d][c[d] - lo[d]];
    // the row's cells along x within reach: the distances fall towards xi's own cell (m) and
    // rise after it, so those out of reach are a prefix and a suffix (counted, not searched)
    const double room = cut2 - across;
    int out_before = 0, in_after = 0;
    for (int k = 0; k < span; ++k) {
      out_before += k < m && e2[0][k] >= room ? 1 : 0;
      in_after += k > m && e2[0][k] < room ? 1 : 0;
    }
    if (e2[0][m] < room) {
      c[0] = lo[0] + out_before;
      const int begin = offset(g.cellIndex(c));
      c[0] = lo[0] + m + in_after;
      const int end = offset(g.cellIndex(c) + 1);
      if constexpr (std::is_same_v<decltype(f(0, 0)), bool>) {
        if (f(begin, end)) return;  // f asked to stop
      } else {
        f(begin, end);
      }
    }
    int d = 1;  // the next row, in cell order
    for (; d < Dim && c[d] == hi[d]; ++d) c[d] = lo[d];
    if (d >= Dim) return;
    ++c[d];
  }
}

/// The identity, the default sort key of a row.
struct ByValue {
  KOKKOS_INLINE_FUNCTION int operator()(int v) const { return v; }
};

/// Sorts v[0, n) by key(v) ascending: Shell sort with Ciura's gaps, in place and without
/// recursion (a row of a few hundred entries, gathered cell by cell, is far from sorted:
/// insertion sort alone costs its length squared).
template <class Key = ByValue> KOKKOS_INLINE_FUNCTION void shellSort(int* v, int n, const Key& key = {}) {
  constexpr int gaps[8] = {701, 301, 132, 57, 23, 10, 4, 1};
  for (int g = 0; g < 8; ++g) {
    const int gap = gaps[g];
    for (int k = gap; k < n; ++k) {
      const int t = v[k], kt = key(t);
      int p = k;
      for (; p >= gap && key(v[p - gap]) > kt; p -= gap) v[p] = v[p - gap];
      v[p] = t;
    }
  }
}

constexpr int radix_sort_capacity = 1024;  ///< longest row the radix sort takes (its buffer)

/// The digit (4 to 8 bits) whose least-significant-digit passes over n entries with keys
/// spanning range_bits cost least: passes x (bins to clear and scan + two sweeps of the row).
KOKKOS_INLINE_FUNCTION int radixDigitBits(int range_bits, int n) {
  int bits = 8;
  for (int b = 4, best = -1; b <= 8; ++b) {
    const int cost = (range_bits + b - 1) / b * ((1 << b) + 2 * n);
    if (best < 0 || cost < best) {
      best = cost;
      bits = b;
    }
  }
  return bits;
}

/// Stable LSD radix passes over src[0, n) by the offset digit(e) = key(e) - lo, whose values
/// span `range`, alternating between src and dst; returns the array holding the sorted entries.
template <class T, class Digit> KOKKOS_INLINE_FUNCTION T* radixPasses(T* src, T* dst, int n, unsigned range, const Digit& digit) {
  int range_bits = 0;
  while (range_bits < 32 && (range >> range_bits) != 0) ++range_bits;
  const int bits = radixDigitBits(range_bits, n), bins = 1 << bits;
  const unsigned mask = static_cast<unsigned>(bins - 1);
  for (int shift = 0; shift < 32 && (range >> shift) != 0; shift += bits) {
    int start[256];
    for (int b = 0; b < bins; ++b) start[b] = 0;
    for (int k = 0; k < n; ++k) ++start[(digit(src[k]) >> shift) & mask];
    for (int b = 0, sum = 0; b < bins; ++b) {
      const int c = start[b];
      start[b] = sum;
      sum += c;
    }
    for (int k = 0; k < n; ++k) dst[start[(digit(src[k]) >> shift) & mask]++] = src[k];
    T* t = src;
    src = dst;
    dst = t;
  }
  return src;
}

/// sortRow() for a key that is a lookup (the matrix column of a neighbour): each entry's key
/// is read once and carried with it, key above value in one 64-bit word, so the passes sweep
/// the row instead of gathering keys (3D bench rows of ~113 entries with keys spanning 19 bits
/// take three passes: two gathers per entry per pass before). 16 kB of buffers: host only.
template <class Key> KOKKOS_INLINE_FUNCTION void sortRowByKey(int* v, int n, const Key& key) {
  using Word = unsigned long long;
  Word a[radix_sort_capacity], b[radix_sort_capacity];
  unsigned lo = 0, hi = 0;
  for (int k = 0; k < n; ++k) {
    const unsigned c = static_cast<unsigned>(key(v[k]));
    lo = k == 0 || c < lo ? c : lo;
    hi = k == 0 || c > hi ? c : hi;
    a[k] = static_cast<Word>(c) << 32 | static_cast<unsigned>(v[k]);
  }
  const Word* sorted = radixPasses(a, b, n, hi - lo, [lo](Word e) { return static_cast<unsigned>(e >> 32) - lo; });
  for (int k = 0; k < n; ++k) v[k] = static_cast<int>(static_cast<unsigned>(sorted[k]));
}

/// Sorts v[0, n) by a non-negative key(v), ascending and stable: least-significant-digit radix
/// sort on digits of key - min(key), as many passes as the row's range of keys needs. The digit
/// (4 to 8 bits) is the one whose passes cost least, each clearing and scanning its bins and
/// sweeping the row twice: a 2D row of ~28 entries spanning 11 bits takes two 6-bit passes, not
/// two 8-bit ones that scan 256 bins each (kernels_throughput 2D 97k step_search 0.063 -> 0.043
/// s, 3D 0.235 -> 0.22). No data-dependent branches: Shell sort spent most of its time in
/// mispredicted ones (measured: 36 ns per entry on rows of 390). Rows longer than
/// radix_sort_capacity go to shellSort.
template <class Key = ByValue> KOKKOS_INLINE_FUNCTION void sortRow(int* v, int n, const Key& key = {}) {
  if (n > radix_sort_capacity) return shellSort(v, n, key);
#if !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__) && !defined(__SYCL_DEVICE_ONLY__)
  if constexpr (!std::is_same_v<Key, ByValue>) return sortRowByKey(v, n, key);
#endif
  int lo = 0, hi = 0;
  for (int k = 0; k < n; ++k) {
    const int c = key(v[k]);
    lo = k == 0 || c < lo ? c : lo;
    hi = k == 0 || c > hi ? c : hi;
  }
  int buffer[radix_sort_capacity];
  const int* sorted = radixPasses(v, buffer, n, static_cast<unsigned>(hi - lo), [&](int e) { return static_cast<unsigned>(key(e) - lo); });
  if (sorted != v)
    for (int k = 0; k < n; ++k) v[k] = sorted[k];
}
}  // namespace Detail

/// Storage of a neighbour search, kept from call to call (the step searches every time the
/// particles move): cells, offsets and entries, allocated only when the points or pairs outgrow
/// them.
template <int Dim, class MemSpace> struct NeighborSearch {
  CellList<Dim, MemSpace> cells;
  Kokkos::View<size_t*, MemSpace> offset;  ///< n_rows + 1
  Kokkos::View<int*, MemSpace> index;      ///< room for the pairs
};

namespace Detail {
/// sortRow() as a call of its own, so that its buffers stay out of the frame of the one-pass
/// search (searchInOnePass, its only caller: Serial).
template <class Key> [[gnu::noinline]] KOKKOS_FUNCTION void sortRowOutOfLine(int* v, int n, const Key& key) {
  sortRow(v, n, key);
}

/// True for execution spaces that run a parallel_scan's rows once each, in order (Serial: one
/// pass with final = true), so that a row can be written where the scan says it starts.
template <class ExecSpace> constexpr bool scansInOrder() {
#ifdef KOKKOS_ENABLE_SERIAL
  return std::is_same_v<ExecSpace, Kokkos::Serial>;
#else
  return false;
#endif
}

/// The cell-ordered points within the cutoff of a point: count() and fill() for the search's
/// passes. Neither branches on the distance test (true for about a quarter of the
/// candidates, at random: as a branch it was mispredicted most of the time).
template <int Dim, class MemSpace> struct StencilVisit {
  ConstPointView<Dim, MemSpace> x;
  CellList<Dim, MemSpace> cells;
  double cutoff, cut2;
  /// f(begin, end, xi, cx) for each range of candidates around point i (forStencilRanges), with
  /// the point's position and the cell-ordered positions as plain arrays (the compiler does not
  /// vectorise loads through a View).
  template <class F> KOKKOS_INLINE_FUNCTION void forRanges(int i, const F& f) const {
    double xi[Dim];
    const double* cx[Dim];
    for (int d = 0; d < Dim; ++d) {
      xi[d] = x(i, d);
      cx[d] = &cells.cell_x(0, d);
    }
    forStencilRanges<Dim, MemSpace>(cells.grid, cells.cell_offset, xi, cutoff, [&](int begin, int end) { f(begin, end, xi, cx); });
  }
  KOKKOS_INLINE_FUNCTION static double distance2(const double (&xi)[Dim], const double* const (&cx)[Dim], int p) {
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double e = xi[d] - cx[d][p];
      r2 += e * e;
    }
    return r2;
  }
  /// The points within the cutoff of point i: a plain sum over each range, which the compiler
  /// vectorises (the positions are one unit-stride array per direction).
  KOKKOS_INLINE_FUNCTION size_t count(int i) const {
    const double cut = cut2;
    size_t total = 0;
    forRanges(i, [&](int begin, int end, const double(&xi)[Dim], const double* const(&cx)[Dim]) {
      double inside = 0.0;  // a double: SSE2 has no 64-bit integer compare, so an integer count does not vectorise
      for (int p = begin; p < end; ++p) inside += distance2(xi, cx, p) < cut ? 1.0 : 0.0;
      total += static_cast<size_t>(inside);
    });
    return total;
  }
  /// Writes the points within the cutoff of point i (their indices) to out(k), k = start,
  /// start + 1, ... (at most up to last); returns the end. A store per candidate, kept only if
  /// k moves past it.
  template <class Out> KOKKOS_INLINE_FUNCTION size_t fill(int i, const Out& out, size_t start, size_t last) const {
    const double cut = cut2;
    const auto points = cells.cell_points;
    size_t k = start;
    forRanges(i, [&](int begin, int end, const double(&xi)[Dim], const double* const(&cx)[Dim]) {
      for (int p = begin; p < end; ++p) {
        const bool inside = distance2(xi, cx, p) < cut;
        if (k < last) out(k) = points(p);
        k += inside ? 1 : 0;
      }
    });
    return k;
  }
};

/// The search in one scan (sequential spaces only: scansInOrder): each row is counted as it is
/// written at the end of the rows before it (its stray stores past its end land where the next
/// row writes) and sorted while it is in L1. False (and nothing usable written) if the pairs do
/// not fit in `index`; `total` is their number either way.
template <class ExecSpace, int Dim, class MemSpace, class Key>
bool searchInOnePass(const ExecSpace& space, const StencilVisit<Dim, MemSpace>& visit, int n_rows, const Kokkos::View<size_t*, MemSpace>& offset,
                     const Kokkos::View<int*, MemSpace>& index, const Key& key, size_t& total) {
  const size_t room = index.extent(0);
  if (room == 0) return false;  // the first search: nothing kept to write into
  Kokkos::parallel_scan(
      "Isph::NeighborList::countAndFill", Kokkos::RangePolicy<ExecSpace>(space, 0, n_rows + 1),
      KOKKOS_LAMBDA(int i, size_t& start, bool) {
        offset(i) = start;  // row n_rows: the total
        if (i == n_rows) return;
        const size_t end = visit.fill(i, index, start, room);
        if (end <= room) sortRowOutOfLine(index.data() + start, static_cast<int>(end - start), key);
        start = end;
      },
      total);
  return total <= room;
}
}  // namespace Detail

/// Neighbours of the first n_rows of the n points x, within `cutoff` (r^2 < cutoff^2), into
/// `store`'s buffers; each row sorted by key(neighbour), stably (ties in cell order, which does
/// not depend on the thread count).
template <class ExecSpace, int Dim, class Key = Detail::ByValue>
NeighborList<typename ExecSpace::memory_space> findNeighbors(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int n_rows,
                                                             int n, double cutoff, NeighborSearch<Dim, typename ExecSpace::memory_space>& store,
                                                             const Key& key = {}) {
  using Mem = typename ExecSpace::memory_space;
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  binPoints(space, x, n, cutoff, store.cells);
  const Detail::StencilVisit<Dim, Mem> visit{x, store.cells, cutoff, cutoff * cutoff};
  if (static_cast<int>(store.offset.extent(0)) != n_rows + 1)
    store.offset = Kokkos::View<size_t*, Mem>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::NeighborList::offset"), n_rows + 1);
  const auto offset = store.offset;
  // one pass where a scan runs its rows in order and the storage kept from the last search
  // holds the pairs; else (or if they outgrew it) count, offsets, fill and sort
  size_t total = 0;
  bool written = false;
  if constexpr (Detail::scansInOrder<ExecSpace>()) written = Detail::searchInOnePass(space, visit, n_rows, offset, store.index, key, total);
  if (!written) {  // what threads and GPUs do (they run a scan's rows in any order)
    Kokkos::parallel_for(
        "Isph::NeighborList::count", Policy(space, 0, n_rows), KOKKOS_LAMBDA(int i) { offset(i) = visit.count(i); });
    total = countsToOffsets(space, "Isph::NeighborList::scan", offset, n_rows);
    Detail::ensureLength(store.index, "Isph::NeighborList::index", total);
    const auto index = store.index;
    Kokkos::parallel_for(
        "Isph::NeighborList::fill", Policy(space, 0, n_rows), KOKKOS_LAMBDA(int i) { visit.fill(i, index, offset(i), offset(i + 1)); });
    Kokkos::parallel_for(  // its own kernel: the sort's buffers stay out of the search's registers
        "Isph::NeighborList::sort", Policy(space, 0, n_rows),
        KOKKOS_LAMBDA(int i) { Detail::sortRow(index.data() + offset(i), static_cast<int>(offset(i + 1) - offset(i)), key); });
  }
  NeighborList<Mem> list;
  list.n_rows = n_rows;
  list.offset = offset;
  list.index = Kokkos::subview(store.index, Kokkos::make_pair(size_t(0), total));
  return list;
}

/// Neighbours of the first n_rows of the n points x, within `cutoff`, rows sorted by index, in
/// storage of their own.
template <class ExecSpace, int Dim>
NeighborList<typename ExecSpace::memory_space> buildNeighborList(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                                                 int n_rows, int n, double cutoff) {
  NeighborSearch<Dim, typename ExecSpace::memory_space> store;
  return findNeighbors(space, x, n_rows, n, cutoff, store);
}

/// used(k) = 1 for every point n_rows + k (k < n - n_rows) within `cutoff` of one of the first
/// n_rows points, else 0: what a halo keeps of its candidates. The owned points are binned into
/// `cells`' storage; each candidate stops at the first one it finds.
template <class ExecSpace, int Dim>
void markNeighbors(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int n_rows, int n, double cutoff,
                   CellList<Dim, typename ExecSpace::memory_space>& cells, const Kokkos::View<int*, typename ExecSpace::memory_space>& used) {
  using Mem = typename ExecSpace::memory_space;
  binPoints(space, x, n_rows, cutoff, cells);
  const auto grid = cells.grid;
  const auto coff = cells.cell_offset;
  const auto cx = cells.cell_x;
  const double cut2 = cutoff * cutoff;
  Kokkos::parallel_for(
      "Isph::NeighborList::mark", Kokkos::RangePolicy<ExecSpace>(space, 0, n - n_rows), KOKKOS_LAMBDA(int k) {
        double y[Dim];
        for (int d = 0; d < Dim; ++d) y[d] = x(n_rows + k, d);  // outside the cells: clamped to the border's
        bool found = false;
        Detail::forStencilRanges<Dim, Mem>(grid, coff, y, cutoff, [&](int begin, int end) {
          for (int p = begin; p < end && !found; ++p) {
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
              const double e = y[d] - cx(p, d);
              r2 += e * e;
            }
            found = r2 < cut2;
          }
          return found;  // stops the stencil
        });
        used(k) = found ? 1 : 0;
      });
}

}  // namespace Isph
