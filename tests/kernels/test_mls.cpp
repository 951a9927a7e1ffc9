// SPDX-License-Identifier: BSD-3-Clause
// The MLS (GMLS) operators of order m = 1 ... 4: exact for polynomials of degree <= m on lattices
// perturbed by up to 0.5 dx; observed orders on a smooth periodic field (gradient >= m - 0.2,
// Laplacian >= m - 1.2 on a lattice perturbed by 0.25 dx); a neighbourhood too small for the
// basis reported with its row and neighbour count, not used.
#include "Discretization.hpp"
#include <kernels/MlsDivergence.hpp>
#include <kernels/MlsGradient.hpp>
#include <kernels/MlsLaplacian.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace Isph;

namespace {

/// f = sum_a c_a (x - x0)^a over the exponents a of total degree <= m, with its gradient and Laplacian.
template <int Dim> struct Polynomial {
  std::vector<std::array<int, Dim>> exponent;
  std::vector<double> coeff;
  Polynomial(int m, unsigned seed) {
    std::array<int, Dim> a{};
    auto add = [&](auto&& self, int d, int left) -> void {
      if (d == Dim) {
        exponent.push_back(a);
        seed = seed * 1103515245u + 12345u;
        coeff.push_back(((seed >> 8) % 2001) / 1000.0 - 1.0);
        return;
      }
      for (int k = 0; k <= left; ++k) {
        a[d] = k;
        self(self, d + 1, left - k);
      }
    };
    add(add, 0, m);
  }
  static double power(double y, int k) { return k <= 0 ? 1.0 : std::pow(y, k); }
  /// d^k/dy_d^k applied k = 0, 1, 2 times along `dir` (dir < 0: the value).
  double eval(const std::array<double, Dim>& x, int dir = -1, int k = 0) const {
    double s = 0.0;
    for (size_t t = 0; t < coeff.size(); ++t) {
      double v = coeff[t];
      for (int d = 0; d < Dim; ++d) {
        const int e = exponent[t][d];
        const double y = x[d] - 0.5;
        if (d != dir) {
          v *= power(y, e);
        } else {
          const double f = k == 1 ? e : e * (e - 1.0);
          v *= f == 0.0 ? 0.0 : f * power(y, e - k);
        }
      }
      s += v;
    }
    return s;
  }
  double laplacian(const std::array<double, Dim>& x) const {
    double s = 0.0;
    for (int d = 0; d < Dim; ++d) s += eval(x, d, 2);
    return s;
  }
};

template <int Dim, class HostPoints> std::array<double, Dim> at(const HostPoints& x, int i) {
  std::array<double, Dim> p;
  for (int d = 0; d < Dim; ++d) p[d] = x(i, d);
  return p;
}

/// Max errors of gradient, divergence and Laplacian of degree-Order polynomials, relative to the
/// largest exact value of each.
template <class Space, int Dim, int Order> std::array<double, 3> polynomialErrors(int points, double chi) {
  using Mem = typename Space::memory_space;
  IsphTest::Discretization<Space, Dim> disc(points, chi);
  MlsOperators<Dim, Order, Mem> ops(disc.n, disc.w.radius());
  const MlsFitFailure failure = computeMlsFit(Space(), disc.nb, disc.w, ops);
  EXPECT_EQ(failure.rows, 0);
  std::vector<Polynomial<Dim>> comp;
  for (int d = 0; d < Dim; ++d) comp.emplace_back(Order, 17u + 31u * d);
  const auto f = disc.field([&](const std::array<double, Dim>& x) { return comp[0].eval(x); });
  PointView<Dim, Mem> u("Isph::Test::u", disc.total);
  {
    auto uh = Kokkos::create_mirror_view(u);
    const auto X = disc.hostPositions();
    for (int i = 0; i < disc.total; ++i)
      for (int d = 0; d < Dim; ++d) uh(i, d) = comp[d].eval(at<Dim>(X, i));
    Kokkos::deep_copy(u, uh);
  }
  PointView<Dim, Mem> g("Isph::Test::g", disc.n);
  ScalarView<Mem> div("Isph::Test::div", disc.n), lap("Isph::Test::lap", disc.n);
  mlsGradient(Space(), disc.nb, disc.w, ops, ConstScalarView<Mem>(f), g);
  mlsDivergence(Space(), disc.nb, disc.w, ops, ConstPointView<Dim, Mem>(u), div);
  if constexpr (Order >= 2) mlsLaplacian(Space(), disc.nb, disc.w, ops, ConstScalarView<Mem>(f), lap);
  const auto gh = IsphTest::toHost(g);
  const auto dh = IsphTest::toHost(div);
  const auto lh = IsphTest::toHost(lap);
  const auto X = disc.hostPositions();
  double e[3] = {}, s[3] = {};
  for (int i = 0; i < disc.n; ++i) {
    const auto x = at<Dim>(X, i);
    double dv = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double gd = comp[0].eval(x, d, 1);
      e[0] = std::max(e[0], std::abs(gh(i, d) - gd));
      s[0] = std::max(s[0], std::abs(gd));
      dv += comp[d].eval(x, d, 1);
    }
    e[1] = std::max(e[1], std::abs(dh(i) - dv));
    s[1] = std::max(s[1], std::abs(dv));
    const double l = comp[0].laplacian(x);
    e[2] = std::max(e[2], Order >= 2 ? std::abs(lh(i) - l) : 0.0);
    s[2] = std::max(s[2], std::abs(l));
  }
  return {e[0] / s[0], e[1] / s[1], Order >= 2 ? e[2] / s[2] : 0.0};
}

template <class Space, int Dim, int Order> void expectExact(int points) {
  for (double chi : {0.0, 0.25, 0.5}) {
    const auto e = polynomialErrors<Space, Dim, Order>(points, chi);
    std::printf("  %dD m=%d chi=%.2f  max relative error: grad %.2e  div %.2e  lap %.2e\n", Dim, Order, chi, e[0], e[1], e[2]);
    EXPECT_LT(e[0], 1e-10);
    EXPECT_LT(e[1], 1e-10);
    EXPECT_LT(e[2], 1e-10);
  }
}

/// Relative RMS errors of the gradient and Laplacian of f = prod_d sin(2 pi x_d).
template <class Space, int Dim, int Order> std::array<double, 2> smoothErrors(int points, double chi) {
  using Mem = typename Space::memory_space;
  IsphTest::Discretization<Space, Dim> disc(points, chi);
  MlsOperators<Dim, Order, Mem> ops(disc.n, disc.w.radius());
  EXPECT_EQ(computeMlsFit(Space(), disc.nb, disc.w, ops).rows, 0);
  const double k = 2.0 * M_PI;
  auto prod = [&](const std::array<double, Dim>& x, int skip) {
    double s = 1.0;
    for (int d = 0; d < Dim; ++d) s *= d == skip ? std::cos(k * x[d]) : std::sin(k * x[d]);
    return s;
  };
  const auto f = disc.field([&](const std::array<double, Dim>& x) { return prod(x, -1); });
  PointView<Dim, Mem> g("Isph::Test::g", disc.n);
  ScalarView<Mem> lap("Isph::Test::lap", disc.n);
  mlsGradient(Space(), disc.nb, disc.w, ops, ConstScalarView<Mem>(f), g);
  mlsLaplacian(Space(), disc.nb, disc.w, ops, ConstScalarView<Mem>(f), lap);
  const auto gh = IsphTest::toHost(g);
  const auto lh = IsphTest::toHost(lap);
  const auto X = disc.hostPositions();
  double eg = 0, ng = 0, el = 0, nl = 0;
  for (int i = 0; i < disc.n; ++i) {
    const auto x = at<Dim>(X, i);
    for (int d = 0; d < Dim; ++d) {
      const double gd = k * prod(x, d);
      eg += (gh(i, d) - gd) * (gh(i, d) - gd);
      ng += gd * gd;
    }
    const double l = -Dim * k * k * prod(x, -1);
    el += (lh(i) - l) * (lh(i) - l);
    nl += l * l;
  }
  return {std::sqrt(eg / ng), std::sqrt(el / nl)};
}

template <class Space, int Dim, int Order> void expectOrders(const int (&points)[2], double chi = 0.25) {
  const auto c = smoothErrors<Space, Dim, Order>(points[0], chi);
  const auto f = smoothErrors<Space, Dim, Order>(points[1], chi);
  const double span = std::log(double(points[1]) / points[0]);
  const double og = std::log(c[0] / f[0]) / span, ol = std::log(c[1] / f[1]) / span;
  std::printf("  %dD m=%d chi=%.2f  %d -> %d points per side: grad %.3e -> %.3e (order %.2f)  lap %.3e -> %.3e (order %.2f)\n", Dim, Order, chi, points[0],
              points[1], c[0], f[0], og, c[1], f[1], ol);
  EXPECT_GE(og, Order - 0.2);
  EXPECT_GE(ol, Order - 1.2);
}

}  // namespace

template <class Space> class MlsTest : public ::testing::Test {};
TYPED_TEST_SUITE(MlsTest, IsphTest::Spaces);

TYPED_TEST(MlsTest, ExactForPolynomialsUpToTheOrder2D) {
  expectExact<TypeParam, 2, 1>(12);
  expectExact<TypeParam, 2, 2>(12);
  expectExact<TypeParam, 2, 3>(12);
  expectExact<TypeParam, 2, 4>(12);
}

TYPED_TEST(MlsTest, ExactForPolynomialsUpToTheOrder3D) {
  expectExact<TypeParam, 3, 1>(8);
  expectExact<TypeParam, 3, 2>(8);
  expectExact<TypeParam, 3, 3>(8);
  expectExact<TypeParam, 3, 4>(8);
}

TYPED_TEST(MlsTest, ObservedOrders2D) {
  expectOrders<TypeParam, 2, 2>({32, 64});
  expectOrders<TypeParam, 2, 3>({32, 64});
  expectOrders<TypeParam, 2, 4>({32, 64});
}

TYPED_TEST(MlsTest, ObservedOrders3D) {
  expectOrders<TypeParam, 3, 2>({16, 24});
  expectOrders<TypeParam, 3, 3>({16, 24});
  expectOrders<TypeParam, 3, 4>({16, 24});
}

TYPED_TEST(MlsTest, TooFewNeighboursForTheBasisIsReported) {
  using Mem = typename TypeParam::memory_space;
  // h = 0.6 dx: the support 1.2 dx holds the 4 nearest lattice neighbours, fewer than the 5
  // monomials of order 2 (order 1 has 2 and fits)
  IsphTest::Discretization<TypeParam, 2> disc(10, 0.0, 0.6);
  MlsOperators<2, 2, Mem> second(disc.n, disc.w.radius());
  const MlsFitFailure f = computeMlsFit(TypeParam(), disc.nb, disc.w, second);
  EXPECT_EQ(f.rows, disc.n);
  EXPECT_EQ(f.row, 0);
  EXPECT_EQ(f.neighbors, 4);
  MlsOperators<2, 1, Mem> first(disc.n, disc.w.radius());
  EXPECT_FALSE(computeMlsFit(TypeParam(), disc.nb, disc.w, first));
  // the failed rows' weights are zero, not garbage
  const auto z = IsphTest::toHost(second.z);
  for (int i = 0; i < disc.n; ++i)
    for (int q = 0; q < MlsOperators<2, 2, Mem>::Q; ++q) EXPECT_EQ(z(i, 0, q), 0.0);
}
