// SPDX-License-Identifier: BSD-3-Clause
// The same neighbour lists and operators under Kokkos Serial and Kokkos OpenMP: rows are sorted
// and every sum runs in row order, so any difference is a race.
#include "Discretization.hpp"
#include <kernels/CorrectionRows.hpp>
#include <tuple>

#ifdef KOKKOS_ENABLE_OPENMP
namespace {

template <class A, class B> void expectSame(const A& a, const B& b, const char* what) {
  auto ha = IsphTest::toHost(a);
  auto hb = IsphTest::toHost(b);
  ASSERT_EQ(ha.size(), hb.size()) << what;
  size_t diff = 0;
  for (size_t k = 0; k < ha.size(); ++k) diff += ha.data()[k] != hb.data()[k] ? 1 : 0;
  EXPECT_EQ(diff, 0u) << what << " differs in " << diff << " of " << ha.size() << " entries";
}

template <class Space, int Dim> auto correctionRows(const IsphTest::Discretization<Space, Dim>& d) {
  using Mem = typename Space::memory_space;
  Isph::TensorView<Dim, Mem> G("Isph::Test::G", d.n), L("Isph::Test::L", d.n);
  Isph::PointView<Dim, Mem> B("Isph::Test::B", d.n);
  Isph::ScalarView<Mem> a("Isph::Test::rows", d.list.numPairs());
  Isph::computeCorrectionsAndRows(Space(), d.nb, d.w, d.V(), G, L, B, a);
  return std::make_tuple(G, L, B, a);
}

template <int Dim> void compareBackends(int m) {
  ASSERT_GE(Kokkos::OpenMP::concurrency(), 2) << "run with OMP_NUM_THREADS=2 to exercise threads";
  IsphTest::Discretization<Kokkos::Serial, Dim> s(m, 0.3);
  IsphTest::Discretization<Kokkos::OpenMP, Dim> o(m, 0.3);
  expectSame(s.points.x, o.points.x, "positions and images");
  expectSame(s.list.offset, o.list.offset, "neighbour offsets");
  expectSame(s.list.index, o.list.index, "neighbour indices");
  expectSame(s.volume, o.volume, "volumes");
  expectSame(s.G, o.G, "G");
  expectSame(s.L, o.L, "L");
  auto f = [](const std::array<double, Dim>& x) { return std::sin(6.0 * x[0]) * std::cos(4.0 * x[1]) + x[Dim - 1]; };
  expectSame(s.gradient(s.field(f)), o.gradient(o.field(f)), "corrected gradient");
  expectSame(s.laplacian(s.field(f)), o.laplacian(o.field(f)), "corrected Laplacian");
  expectSame(s.laplacian(s.field(f), false), o.laplacian(o.field(f), false), "uncorrected Laplacian");
  expectSame(s.coefficients(), o.coefficients(), "Laplacian coefficients");
  // the step's path: G, L, B and the rows from the host's row buffer (lanes summed in order)
  const auto [sG, sL, sB, sa] = correctionRows(s);
  const auto [oG, oL, oB, oa] = correctionRows(o);
  expectSame(sG, oG, "G (one row buffer)");
  expectSame(sL, oL, "L (one row buffer)");
  expectSame(sB, oB, "B (one row buffer)");
  expectSame(sa, oa, "Laplacian rows (one row buffer)");
}

}  // namespace

TEST(Backends, SerialAndOpenMPAgree2D) {
  compareBackends<2>(64);
}
TEST(Backends, SerialAndOpenMPAgree3D) {
  compareBackends<3>(16);
}
#endif
