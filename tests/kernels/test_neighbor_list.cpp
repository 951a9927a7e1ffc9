// SPDX-License-Identifier: BSD-3-Clause
// Cell-list neighbour search against brute force: random and lattice sets, points on cell
// faces, periodic wrap, empty cells, one point, boxes barely larger than the cutoff.
#include "Spaces.hpp"
#include <kernels/Lattice.hpp>
#include <kernels/NeighborList.hpp>
#include <kernels/PeriodicImages.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

using namespace Isph;

namespace {

using Rows = std::vector<std::vector<int>>;

template <int Dim, class HostX> Rows bruteForce(const HostX& x, int n_rows, int n, double cutoff, const Box<Dim>* periodic_box = nullptr) {
  Rows rows(n_rows);
  for (int i = 0; i < n_rows; ++i)
    for (int j = 0; j < n; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        double e = x(i, d) - x(j, d);
        if (periodic_box && periodic_box->periodic[d]) e -= periodic_box->length(d) * std::round(e / periodic_box->length(d));
        r2 += e * e;
      }
      if (r2 < cutoff * cutoff) rows[i].push_back(j);
    }
  return rows;
}

template <class Mem> Rows toRows(const NeighborList<Mem>& list, const std::vector<int>* map = nullptr) {
  auto off = IsphTest::toHost(list.offset);
  auto idx = IsphTest::toHost(list.index);
  Rows rows(list.n_rows);
  for (int i = 0; i < list.n_rows; ++i) {
    for (size_t k = off(i); k < off(i + 1); ++k) rows[i].push_back(map ? (*map)[idx(k)] : idx(k));
    if (map) std::sort(rows[i].begin(), rows[i].end());
  }
  return rows;
}

template <int Dim, class Space> PointView<Dim, typename Space::memory_space> fromHost(const std::vector<std::array<double, Dim>>& p) {
  PointView<Dim, typename Space::memory_space> x("Isph::Test::x", p.size());
  auto h = Kokkos::create_mirror_view(x);
  for (size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < Dim; ++d) h(i, d) = p[i][d];
  Kokkos::deep_copy(x, h);
  return x;
}

template <int Dim> std::vector<std::array<double, Dim>> randomPoints(int n, double lo, double hi, std::uint64_t seed) {
  std::vector<std::array<double, Dim>> p(n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) p[i][d] = lo + (hi - lo) * 0.5 * (1.0 + uniformSigned(seed, i, d));
  return p;
}

template <class Space, int Dim> void checkAgainstBruteForce(const std::vector<std::array<double, Dim>>& p, int n_rows, double cutoff) {
  auto x = fromHost<Dim, Space>(p);
  const auto list = buildNeighborList(Space(), ConstPointView<Dim, typename Space::memory_space>(x), n_rows, static_cast<int>(p.size()), cutoff);
  const Rows got = toRows(list);
  const Rows want = bruteForce<Dim>(IsphTest::toHost(x), n_rows, static_cast<int>(p.size()), cutoff);
  ASSERT_EQ(got.size(), want.size());
  for (int i = 0; i < n_rows; ++i) ASSERT_EQ(got[i], want[i]) << "row " << i;
  EXPECT_EQ(IsphTest::toHost(list.offset)(n_rows), list.numPairs());
}

/// Periodic set: images within the cutoff appended, rows mapped back to their sources.
template <class Space, int Dim> void checkPeriodic(const Box<Dim>& box, const Kokkos::Array<int, Dim>& n, double chi, double cutoff) {
  auto x = makeLattice(Space(), box, n, chi, 7);
  const int np = static_cast<int>(x.extent(0));
  const auto img = appendPeriodicImages(Space(), ConstPointView<Dim, typename Space::memory_space>(x), np, box, cutoff);
  const auto list = buildNeighborList(Space(), ConstPointView<Dim, typename Space::memory_space>(img.x), np, np + img.numImages(), cutoff);
  std::vector<int> source(np + img.numImages());
  auto src = IsphTest::toHost(img.source);
  for (int i = 0; i < np; ++i) source[i] = i;
  for (int k = 0; k < img.numImages(); ++k) source[np + k] = src(k);
  const Rows got = toRows(list, &source);
  const Rows want = bruteForce<Dim>(IsphTest::toHost(x), np, np, cutoff, &box);
  for (int i = 0; i < np; ++i) ASSERT_EQ(got[i], want[i]) << "row " << i;
}

}  // namespace

template <class Space> class NeighborListTest : public ::testing::Test {};
TYPED_TEST_SUITE(NeighborListTest, IsphTest::Spaces);

TYPED_TEST(NeighborListTest, RandomPoints) {
  checkAgainstBruteForce<TypeParam, 2>(randomPoints<2>(1500, -1.0, 2.0, 1), 1500, 0.17);
  checkAgainstBruteForce<TypeParam, 3>(randomPoints<3>(1500, 0.0, 1.0, 2), 1500, 0.21);
  checkAgainstBruteForce<TypeParam, 3>(randomPoints<3>(800, 0.0, 1.0, 3), 300, 0.3);  // rows < points (ghosts)
}

TYPED_TEST(NeighborListTest, LatticeWithPairsAtTheCutoff) {
  // spacing 0.1, cutoff exactly 2 spacings: pairs at the cutoff distance are excluded both ways
  std::vector<std::array<double, 2>> p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 17; ++j) p.push_back({0.1 * i, 0.1 * j});
  checkAgainstBruteForce<TypeParam, 2>(p, static_cast<int>(p.size()), 0.2);
  std::vector<std::array<double, 3>> q;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 7; ++k) q.push_back({0.1 * i, 0.1 * j, 0.1 * k});
  checkAgainstBruteForce<TypeParam, 3>(q, static_cast<int>(q.size()), 0.3);
}

TYPED_TEST(NeighborListTest, PointsOnCellFaces) {
  // extent 4 and cutoff 0.99 give 4 cells of width exactly 1: every fourth lattice line lies on a face
  std::vector<std::array<double, 2>> p;
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j) p.push_back({0.25 * i, 0.25 * j});
  checkAgainstBruteForce<TypeParam, 2>(p, static_cast<int>(p.size()), 0.99);
  std::vector<std::array<double, 3>> q;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j)
      for (int k = 0; k <= 8; ++k) q.push_back({0.5 * i, 0.5 * j, 0.5 * k});
  checkAgainstBruteForce<TypeParam, 3>(q, static_cast<int>(q.size()), 0.99);
}

TYPED_TEST(NeighborListTest, EmptyCellsAndSparseSets) {
  auto a = randomPoints<3>(200, 0.0, 0.2, 4), b = randomPoints<3>(200, 5.0, 5.2, 5);
  a.insert(a.end(), b.begin(), b.end());  // two clusters, the cells between them are empty
  checkAgainstBruteForce<TypeParam, 3>(a, static_cast<int>(a.size()), 0.05);
  checkAgainstBruteForce<TypeParam, 2>(randomPoints<2>(50, 0.0, 1000.0, 6), 50, 0.01);  // almost no pairs
}

TYPED_TEST(NeighborListTest, OnePointAndNone) {
  checkAgainstBruteForce<TypeParam, 2>({{0.3, 0.4}}, 1, 0.5);
  checkAgainstBruteForce<TypeParam, 3>({{0.3, 0.4, 0.5}}, 1, 0.5);
  checkAgainstBruteForce<TypeParam, 3>({}, 0, 0.5);
}

TYPED_TEST(NeighborListTest, BoxBarelyLargerThanCutoff) {
  checkAgainstBruteForce<TypeParam, 2>(randomPoints<2>(300, 0.0, 1.001, 8), 300, 1.0);
  checkAgainstBruteForce<TypeParam, 3>(randomPoints<3>(300, 0.0, 1.0, 9), 300, 0.999);
}

TYPED_TEST(NeighborListTest, PeriodicWrap) {
  Box<2> b2{{0.0, -1.0}, {1.0, 2.0}, {true, true}};
  checkPeriodic<TypeParam, 2>(b2, {20, 60}, 0.25, 0.15);
  Box<2> half{{0.0, 0.0}, {1.0, 1.0}, {true, false}};  // periodic in x only
  checkPeriodic<TypeParam, 2>(half, {24, 24}, 0.5, 0.13);
  Box<3> b3{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true}};
  checkPeriodic<TypeParam, 3>(b3, {12, 12, 12}, 0.25, 0.25);
}

TYPED_TEST(NeighborListTest, PeriodicBoxBarelyTwiceTheCutoff) {
  // the smallest periodic box this design admits: L = 2 cutoff (1 + 1e-9); every pair still unique
  const double cutoff = 0.5 / (1.0 + 1e-9);
  Box<2> b2{{0.0, 0.0}, {1.0, 1.0}, {true, true}};
  checkPeriodic<TypeParam, 2>(b2, {10, 10}, 0.4, cutoff);
  Box<3> b3{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true}};
  checkPeriodic<TypeParam, 3>(b3, {6, 6, 6}, 0.4, cutoff);
}

TYPED_TEST(NeighborListTest, RowSortAgainstStdSort) {
  // the radix path (ranges of 1 to 4 bytes, duplicates, empty and one-entry rows) and the
  // Shell sort beyond its capacity, one row per work item
  using Mem = typename TypeParam::memory_space;
  const int cap = Detail::radix_sort_capacity;
  const std::vector<int> lengths{0, 1, 2, 7, 390, cap, cap + 1, 3000};
  const std::vector<long long> ranges{1, 200, 70000, 20000000, 2147483647LL};
  std::vector<size_t> offset{0};
  std::vector<int> values;
  std::uint64_t seed = 11;
  for (int n : lengths)
    for (long long range : ranges) {
      for (int k = 0; k < n; ++k) values.push_back(static_cast<int>((0.5 + 0.5 * uniformSigned(seed, values.size(), 0)) * range) % 2147483647);
      offset.push_back(values.size());
      ++seed;
    }
  Kokkos::View<int*, Mem> v("Isph::Test::rows", values.size());
  Kokkos::View<size_t*, Mem> off("Isph::Test::offset", offset.size());
  auto hv = Kokkos::create_mirror_view(v);
  auto ho = Kokkos::create_mirror_view(off);
  for (size_t k = 0; k < values.size(); ++k) hv(k) = values[k];
  for (size_t r = 0; r < offset.size(); ++r) ho(r) = offset[r];
  Kokkos::deep_copy(v, hv);
  Kokkos::deep_copy(off, ho);
  Kokkos::parallel_for(
      "Isph::Test::sortRows", Kokkos::RangePolicy<TypeParam>(0, static_cast<int>(offset.size()) - 1),
      KOKKOS_LAMBDA(int r) { Detail::sortRow(v.data() + off(r), static_cast<int>(off(r + 1) - off(r))); });
  const auto got = IsphTest::toHost(v);
  for (size_t r = 0; r + 1 < offset.size(); ++r) {
    std::vector<int> want(values.begin() + offset[r], values.begin() + offset[r + 1]);
    std::sort(want.begin(), want.end());
    for (size_t k = offset[r]; k < offset[r + 1]; ++k) ASSERT_EQ(got(k), want[k - offset[r]]) << "row " << r << " entry " << k - offset[r];
  }
  // by a key that is a lookup (the step's: the matrix column), stably: the packed path
  struct Scrambled {
    KOKKOS_INLINE_FUNCTION int operator()(int j) const { return static_cast<int>((static_cast<long long>(j) * 7919) % 1000003); }
  };
  for (size_t k = 0; k < values.size(); ++k) hv(k) = values[k];  // hv may be v itself (host spaces)
  Kokkos::deep_copy(v, hv);
  Kokkos::parallel_for(
      "Isph::Test::sortRowsByKey", Kokkos::RangePolicy<TypeParam>(0, static_cast<int>(offset.size()) - 1),
      KOKKOS_LAMBDA(int r) { Detail::sortRow(v.data() + off(r), static_cast<int>(off(r + 1) - off(r)), Scrambled{}); });
  const auto keyed = IsphTest::toHost(v);
  for (size_t r = 0; r + 1 < offset.size(); ++r) {
    if (offset[r + 1] - offset[r] > static_cast<size_t>(cap)) continue;  // Shell sort: not stable
    std::vector<int> want(values.begin() + offset[r], values.begin() + offset[r + 1]);
    std::stable_sort(want.begin(), want.end(), [](int a, int b) { return Scrambled{}(a) < Scrambled{}(b); });
    for (size_t k = offset[r]; k < offset[r + 1]; ++k) ASSERT_EQ(keyed(k), want[k - offset[r]]) << "keyed row " << r << " entry " << k - offset[r];
  }
}

TYPED_TEST(NeighborListTest, SearchInKeptStorageFollowsMovingPoints) {
  // the step's search: the same storage every call, the points moved in between (more pairs,
  // then fewer); each result equals brute force, rows ordered by a key (here: reversed index,
  // as the step orders by matrix column), and once the storage has settled it is not replaced.
  // On Serial, calls 2 and 3 take the one-pass search (count, fill and sort in one scan) and
  // call 1, whose pairs outgrow the storage, falls back to the two passes after it
  using Space = TypeParam;
  using Mem = typename Space::memory_space;
  struct Reversed {
    int n;
    KOKKOS_INLINE_FUNCTION int operator()(int j) const { return n - 1 - j; }
  };
  NeighborSearch<3, Mem> store;
  const int n = 900, rows = 600;
  const int* storage = nullptr;
  for (int call = 0; call < 4; ++call) {
    const double hi = call == 1 ? 0.8 : 1.0;  // call 1: denser, so the pairs outgrow the storage
    auto x = fromHost<3, Space>(randomPoints<3>(n, 0.0, hi, 20 + call));
    const auto list = findNeighbors(Space(), ConstPointView<3, Mem>(x), rows, n, 0.2, store, Reversed{n});
    Rows got = toRows(list);
    for (auto& r : got) {
      for (size_t k = 1; k < r.size(); ++k) ASSERT_GT(r[k - 1], r[k]) << "call " << call << ": a row not in key order";
      std::reverse(r.begin(), r.end());
    }
    const Rows want = bruteForce<3>(IsphTest::toHost(x), rows, n, 0.2);
    for (int i = 0; i < rows; ++i) ASSERT_EQ(got[i], want[i]) << "call " << call << ", row " << i;
    if (call == 3) {
      EXPECT_EQ(store.index.data(), storage) << "the storage was replaced although the pairs fit";
    }
    storage = store.index.data();
  }
}

TYPED_TEST(NeighborListTest, CellsHoldTheirPointsInOrder) {
  // deterministic whatever the thread count: the binning's atomics scatter the points of a
  // cell, the cell list puts them back in ascending order
  using Mem = typename TypeParam::memory_space;
  auto x = fromHost<3, TypeParam>(randomPoints<3>(5000, 0.0, 1.0, 31));
  const auto cells = buildCellList(TypeParam(), ConstPointView<3, Mem>(x), 5000, 0.3);
  const auto off = IsphTest::toHost(cells.cell_offset);
  const auto pts = IsphTest::toHost(cells.cell_points);
  std::vector<int> seen(5000, 0);
  for (int c = 0; c < cells.grid.numCells(); ++c)
    for (int k = off(c); k < off(c + 1); ++k) {
      if (k > off(c)) {
        ASSERT_LT(pts(k - 1), pts(k)) << "cell " << c;
      }
      ++seen[pts(k)];
    }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 5000) << "every point in exactly one cell";
}

TYPED_TEST(NeighborListTest, HaloMarksExactlyTheCandidatesNearAnOwnedPoint) {
  // owned points in a unit cube, candidates around and beyond it (some far outside the owned
  // points' grid, whose cells clamp to its border): marked iff within the cutoff of an owned one
  using Mem = typename TypeParam::memory_space;
  auto p = randomPoints<3>(700, 0.0, 1.0, 40);
  const auto q = randomPoints<3>(1300, -0.6, 1.6, 41);
  p.insert(p.end(), q.begin(), q.end());
  auto x = fromHost<3, TypeParam>(p);
  Kokkos::View<int*, Mem> used("Isph::Test::used", 1300);
  CellList<3, Mem> cells;
  markNeighbors(TypeParam(), ConstPointView<3, Mem>(x), 700, 2000, 0.15, cells, used);
  const auto got = IsphTest::toHost(used);
  const auto hx = IsphTest::toHost(x);
  int marked = 0;
  for (int k = 0; k < 1300; ++k) {
    bool near = false;
    for (int i = 0; i < 700 && !near; ++i) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) r2 += (hx(700 + k, d) - hx(i, d)) * (hx(700 + k, d) - hx(i, d));
      near = r2 < 0.15 * 0.15;
    }
    ASSERT_EQ(got(k), near ? 1 : 0) << "candidate " << k;
    marked += near;
  }
  EXPECT_GT(marked, 100);
  EXPECT_LT(marked, 1200);
}

TEST(NeighborStencil, VisitsOnlyTheCellsTheSphereReaches) {
  // a perturbed 3D lattice, cutoff 3 spacings (the bench's ~112 pairs per point): the whole
  // stencil of 5^3 half-cutoff cells would hold 3.7 candidates per pair, the pruned one 2.5;
  // every pair is among them and they come in cell order
  using Mem = Kokkos::HostSpace;
  const int side = 24, n = side * side * side;
  const double cutoff = 3.0;
  const auto p = [&] {
    std::vector<std::array<double, 3>> q(n);
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) q[i][d] = (d == 0 ? i % side : d == 1 ? (i / side) % side : i / (side * side)) + 0.25 * uniformSigned(5, i, d);
    return q;
  }();
  auto x = fromHost<3, Kokkos::Serial>(p);
  CellList<3, Mem> cells;
  binPoints(Kokkos::Serial(), ConstPointView<3, Mem>(x), n, cutoff, cells);
  long long candidates = 0, pairs = 0, rows = 0;
  for (int i = 0; i < n; ++i) {
    const bool interior = [&] {
      for (int d = 0; d < 3; ++d)
        if (p[i][d] < cutoff + 1 || p[i][d] > side - 2 - cutoff) return false;
      return true;
    }();
    const double xi[3] = {p[i][0], p[i][1], p[i][2]};
    int last_end = -1;
    long long in = 0, seen = 0;
    Detail::forStencilRanges<3, Mem>(cells.grid, cells.cell_offset, xi, cutoff, [&](int begin, int end) {
      ASSERT_GT(begin, last_end - 1) << "ranges in cell order";
      last_end = end;
      seen += end - begin;
      for (int q = begin; q < end; ++q) {
        double r2 = 0.0;
        for (int d = 0; d < 3; ++d) r2 += (xi[d] - cells.cell_x(q, d)) * (xi[d] - cells.cell_x(q, d));
        in += r2 < cutoff * cutoff;
      }
    });
    long long want = 0;
    for (int j = 0; j < n; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) r2 += (p[i][d] - p[j][d]) * (p[i][d] - p[j][d]);
      want += r2 < cutoff * cutoff;
    }
    ASSERT_EQ(in, want) << "point " << i;
    if (!interior) continue;
    candidates += seen;
    pairs += in;
    ++rows;
  }
  ASSERT_GT(rows, 1000);
  const double ratio = static_cast<double>(candidates) / static_cast<double>(pairs);
  EXPECT_LT(ratio, 2.7) << "candidates per pair";
  EXPECT_GT(ratio, 1.5);
}
