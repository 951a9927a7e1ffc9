// SPDX-License-Identifier: BSD-3-Clause
// Consistency: the corrected gradient and divergence are exact for linear fields and the
// corrected Laplacian for quadratic ones, on lattices perturbed by up to half a spacing; the
// assembled Laplacian row applied to a field equals the operator; the one-pass corrections (G,
// L and the rows' gradient term from one set of moments) equal the separate ones.
#include "Discretization.hpp"
#include <kernels/CorrectionRows.hpp>
#include <cmath>

using namespace Isph;

namespace {

template <class Space, int Dim> void checkExactness(int m, double chi) {
  using Mem = typename Space::memory_space;
  IsphTest::Discretization<Space, Dim> disc(m, chi);
  const double a[3] = {1.7, -0.9, 0.4}, c0 = 0.3;
  const double H[3][3] = {{2.0, 0.7, -0.3}, {0.7, -1.1, 0.5}, {-0.3, 0.5, 0.8}};
  double trH = 0.0, amax = 0.0;
  for (int d = 0; d < Dim; ++d) {
    trH += H[d][d];
    amax = std::max(amax, std::abs(a[d]));
  }
  auto linear = disc.field([&](const std::array<double, Dim>& x) {
    double s = c0;
    for (int d = 0; d < Dim; ++d) s += a[d] * x[d];
    return s;
  });
  auto quadratic = disc.field([&](const std::array<double, Dim>& x) {
    double s = c0;
    for (int d = 0; d < Dim; ++d) {
      s += a[d] * x[d];
      for (int e = 0; e < Dim; ++e) s += 0.5 * H[d][e] * x[d] * x[e];
    }
    return s;
  });
  // u = M x: divergence tr M; take M = H + a (x) e_0 (not symmetric)
  PointView<Dim, Mem> u("Isph::Test::u", disc.total);
  {
    auto hu = Kokkos::create_mirror_view(u);
    auto x = disc.hostPositions();
    for (int i = 0; i < disc.total; ++i)
      for (int c = 0; c < Dim; ++c) {
        hu(i, c) = 0.0;
        for (int d = 0; d < Dim; ++d) hu(i, c) += (H[c][d] + (d == 0 ? a[c] : 0.0)) * x(i, d);
      }
    Kokkos::deep_copy(u, hu);
  }
  const double trM = trH + a[0];

  auto grad = IsphTest::toHost(disc.gradient(linear));
  auto lap = IsphTest::toHost(disc.laplacian(quadratic));
  ScalarView<Mem> div("Isph::Test::div", disc.n);
  correctedDivergence(Space(), disc.nb, disc.w, disc.V(), disc.cG(), ConstPointView<Dim, Mem>(u), div);
  auto hdiv = IsphTest::toHost(div);
  auto coeff = IsphTest::toHost(disc.coefficients());
  auto off = IsphTest::toHost(disc.list.offset);
  auto idx = IsphTest::toHost(disc.list.index);
  auto q = IsphTest::toHost(quadratic);

  double eg = 0.0, el = 0.0, ed = 0.0, erow = 0.0;
  for (int i = 0; i < disc.n; ++i) {
    for (int d = 0; d < Dim; ++d) eg = std::max(eg, std::abs(grad(i, d) - a[d]) / amax);
    el = std::max(el, std::abs(lap(i) - trH) / std::abs(trH));
    ed = std::max(ed, std::abs(hdiv(i) - trM) / std::abs(trM));
    double row = 0.0;
    for (size_t k = off(i); k < off(i + 1); ++k) row += coeff(k) * q(idx(k));
    erow = std::max(erow, std::abs(row - lap(i)) / std::abs(trH));
  }
  EXPECT_LT(eg, 1e-10) << "gradient of a linear field, chi = " << chi;
  EXPECT_LT(ed, 1e-10) << "divergence of a linear field, chi = " << chi;
  EXPECT_LT(el, 1e-10) << "Laplacian of a quadratic field, chi = " << chi;
  EXPECT_LT(erow, 1e-10) << "assembled row vs operator, chi = " << chi;
}

}  // namespace

template <class Space> class ExactnessTest : public ::testing::Test {};
TYPED_TEST_SUITE(ExactnessTest, IsphTest::Spaces);

TYPED_TEST(ExactnessTest, Linear2DAndQuadratic2D) {
  for (double chi : {0.0, 0.1, 0.25, 0.5}) checkExactness<TypeParam, 2>(24, chi);
}
TYPED_TEST(ExactnessTest, Linear3DAndQuadratic3D) {
  for (double chi : {0.0, 0.1, 0.25, 0.5}) checkExactness<TypeParam, 3>(10, chi);
}

TYPED_TEST(ExactnessTest, LaplacianRowsSumToZeroAndVolumesTileTheBox) {
  IsphTest::Discretization<TypeParam, 2> disc(20, 0.25);
  auto coeff = IsphTest::toHost(disc.coefficients());
  auto off = IsphTest::toHost(disc.list.offset);
  auto V = IsphTest::toHost(disc.volume);
  double vsum = 0.0;
  for (int i = 0; i < disc.n; ++i) {
    double s = 0.0, scale = 0.0;
    for (size_t k = off(i); k < off(i + 1); ++k) {
      s += coeff(k);
      scale = std::max(scale, std::abs(coeff(k)));
    }
    EXPECT_LT(std::abs(s), 1e-12 * scale);
    vsum += V(i);
  }
  EXPECT_NEAR(vsum, 1.0, 0.02);  // Shepard volumes approximate the unit box's area
}

namespace {
template <class Space, int Dim> void checkOnePassCorrections(int m, double chi) {
  using Mem = typename Space::memory_space;
  IsphTest::Discretization<Space, Dim> disc(m, chi);  // G and L by the separate kernels
  TensorView<Dim, Mem> G("Isph::Test::G1", disc.n), L("Isph::Test::L1", disc.n);
  PointView<Dim, Mem> B("Isph::Test::B", disc.n);
  computeCorrections(Space(), disc.nb, disc.w, disc.V(), G, L, B);
  ScalarView<Mem> rows("Isph::Test::rows", disc.list.numPairs());
  laplacianCoefficients(Space(), disc.nb, disc.w, disc.V(), ConstTensorView<Dim, Mem>(L), ConstPointView<Dim, Mem>(B), rows);
  auto g0 = IsphTest::toHost(disc.G), l0 = IsphTest::toHost(disc.L), g1 = IsphTest::toHost(G), l1 = IsphTest::toHost(L);
  for (int i = 0; i < disc.n; ++i)
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) {
        ASSERT_NEAR(g1(i, a, b), g0(i, a, b), 1e-12 * (1.0 + std::abs(g0(i, a, b)))) << "G, row " << i;
        ASSERT_NEAR(l1(i, a, b), l0(i, a, b), 1e-10 * (1.0 + std::abs(l0(i, a, b)))) << "L, row " << i;
      }
  auto want = IsphTest::toHost(disc.coefficients()), got = IsphTest::toHost(rows);
  auto off = IsphTest::toHost(disc.list.offset);
  for (int i = 0; i < disc.n; ++i) {
    double scale = 0.0;
    for (size_t k = off(i); k < off(i + 1); ++k) scale = std::max(scale, std::abs(want(k)));
    for (size_t k = off(i); k < off(i + 1); ++k) ASSERT_NEAR(got(k), want(k), 1e-10 * scale) << "row " << i << " entry " << k - off(i);
  }
}
}  // namespace

TYPED_TEST(ExactnessTest, OnePassCorrectionsEqualSeparateOnes) {
  for (double chi : {0.0, 0.25, 0.5}) {
    checkOnePassCorrections<TypeParam, 2>(20, chi);
    checkOnePassCorrections<TypeParam, 3>(10, chi);
  }
}

namespace {
/// The step's path (kernels/CorrectionRows.hpp: G, L, B and the rows from one row buffer on the
/// host) against the pair-by-pair kernels; h_over_dx 2 in 3D gives ~270 pairs per row, so the
/// rows take several of the buffer's chunks.
template <class Space, int Dim> void checkCorrectionRows(int m, double chi, double h_over_dx) {
  using Mem = typename Space::memory_space;
  IsphTest::Discretization<Space, Dim> disc(m, chi, h_over_dx);
  TensorView<Dim, Mem> G0("Isph::Test::G0", disc.n), L0("Isph::Test::L0", disc.n), G1("Isph::Test::G1", disc.n), L1("Isph::Test::L1", disc.n);
  PointView<Dim, Mem> B0("Isph::Test::B0", disc.n), B1("Isph::Test::B1", disc.n);
  ScalarView<Mem> rows0("Isph::Test::rows0", disc.list.numPairs()), rows1("Isph::Test::rows1", disc.list.numPairs());
  computeCorrections(Space(), disc.nb, disc.w, disc.V(), G0, L0, B0);
  laplacianCoefficients(Space(), disc.nb, disc.w, disc.V(), ConstTensorView<Dim, Mem>(L0), ConstPointView<Dim, Mem>(B0), rows0);
  computeCorrectionsAndRows(Space(), disc.nb, disc.w, disc.V(), G1, L1, B1, rows1);
  auto g0 = IsphTest::toHost(G0), l0 = IsphTest::toHost(L0), g1 = IsphTest::toHost(G1), l1 = IsphTest::toHost(L1);
  auto b0 = IsphTest::toHost(B0), b1 = IsphTest::toHost(B1);
  for (int i = 0; i < disc.n; ++i)
    for (int a = 0; a < Dim; ++a) {
      ASSERT_NEAR(b1(i, a), b0(i, a), 1e-11 * (1.0 + std::abs(b0(i, a)))) << "B, row " << i;
      for (int b = 0; b < Dim; ++b) {
        ASSERT_NEAR(g1(i, a, b), g0(i, a, b), 1e-12 * (1.0 + std::abs(g0(i, a, b)))) << "G, row " << i;
        ASSERT_NEAR(l1(i, a, b), l0(i, a, b), 1e-11 * (1.0 + std::abs(l0(i, a, b)))) << "L, row " << i;
      }
    }
  auto want = IsphTest::toHost(rows0), got = IsphTest::toHost(rows1);
  auto off = IsphTest::toHost(disc.list.offset);
  size_t longest = 0;
  for (int i = 0; i < disc.n; ++i) {
    double scale = 0.0, sum = 0.0;
    longest = std::max(longest, off(i + 1) - off(i));
    for (size_t k = off(i); k < off(i + 1); ++k) scale = std::max(scale, std::abs(want(k)));
    for (size_t k = off(i); k < off(i + 1); ++k) {
      ASSERT_NEAR(got(k), want(k), 1e-11 * scale) << "row " << i << " entry " << k - off(i);
      sum += got(k);
    }
    ASSERT_LT(std::abs(sum), 1e-12 * scale) << "row " << i << " does not sum to zero";
  }
  if (h_over_dx >= 2.0) {
    EXPECT_GT(longest, 256u) << "the rows should outgrow two of the buffer's chunks";
  }
}
}  // namespace

TYPED_TEST(ExactnessTest, CorrectionRowsEqualThePairByPairKernels) {
  for (double chi : {0.0, 0.25, 0.5}) {
    checkCorrectionRows<TypeParam, 2>(20, chi, 1.5);
    checkCorrectionRows<TypeParam, 3>(10, chi, 1.5);
  }
  checkCorrectionRows<TypeParam, 3>(10, 0.25, 2.0);
}
