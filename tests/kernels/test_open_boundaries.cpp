// SPDX-License-Identifier: BSD-3-Clause
// Open boundaries (kernels/OpenBoundaries.hpp, kernels/FluidFit.hpp), on a lattice cut by an
// oblique plane (fluid on the side its normal points to, a layer one support thick behind it):
// the outflow's velocity is exact for a field quadratic along the plane and constant across it
// (a developed flow), the inflow's pressure for a linear field, in 2D and 3D.
#include "Spaces.hpp"
#include <kernels/NeighborList.hpp>
#include <kernels/OpenBoundaries.hpp>
#include <kernels/WendlandC2.hpp>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

using namespace Isph;

namespace {

template <class Space, int Dim> struct CutLattice {
  using Mem = typename Space::memory_space;
  int n_fluid = 0, total = 0;
  double dx = 0.1, n[Dim] = {};
  WendlandC2<Dim> w{1.5 * 0.1};
  PointView<Dim, Mem> x, u, normal;
  ScalarView<Mem> volume, depth, p;
  Kokkos::View<int*, Mem> kind;
  NeighborList<Mem> list;
  Neighborhood<Dim, Mem> nb;

  /// Sites of a lattice (spacing dx, 20 per side, offset from the plane) in front of the plane
  /// through the origin with normal n (fluid) or behind it by less than one support (`boundary`);
  /// fluid fields u_d = field(d, x), p = pressure(x); the boundary's zero.
  template <class Field, class Pressure> CutLattice(const double (&n_)[Dim], int boundary, const Field& field, const Pressure& pressure) {
    double len = 0.0;
    for (int d = 0; d < Dim; ++d) len += n_[d] * n_[d];
    for (int d = 0; d < Dim; ++d) n[d] = n_[d] / std::sqrt(len);
    std::vector<std::array<double, Dim>> fluid, layer;
    std::vector<double> layer_depth;
    const int m = 20, sites = Dim == 2 ? m * m : m * m * m;
    for (int s = 0; s < sites; ++s) {
      std::array<double, Dim> q;
      int t = s;
      for (int d = 0; d < Dim; ++d, t /= m) q[d] = (t % m - m / 2 + 0.37) * dx;
      double sd = 0.0;
      for (int d = 0; d < Dim; ++d) sd += q[d] * n[d];
      if (sd > 0.0)
        fluid.push_back(q);
      else if (sd > -w.radius())
        layer.push_back(q), layer_depth.push_back(-sd);
    }
    n_fluid = static_cast<int>(fluid.size());
    total = n_fluid + static_cast<int>(layer.size());
    x = PointView<Dim, Mem>("Isph::Test::x", total);
    u = PointView<Dim, Mem>("Isph::Test::u", total);
    normal = PointView<Dim, Mem>("Isph::Test::normal", total);
    volume = ScalarView<Mem>("Isph::Test::V", total);
    depth = ScalarView<Mem>("Isph::Test::depth", total);
    p = ScalarView<Mem>("Isph::Test::p", total);
    kind = Kokkos::View<int*, Mem>("Isph::Test::kind", total);
    auto hx = Kokkos::create_mirror_view(x), hu = Kokkos::create_mirror_view(u), hn = Kokkos::create_mirror_view(normal);
    auto hV = Kokkos::create_mirror_view(volume), hd = Kokkos::create_mirror_view(depth), hp = Kokkos::create_mirror_view(p);
    auto hk = Kokkos::create_mirror_view(kind);
    for (int k = 0; k < total; ++k) {
      const bool f = k < n_fluid;
      const auto& q = f ? fluid[k] : layer[k - n_fluid];
      double xk[Dim];
      for (int d = 0; d < Dim; ++d) xk[d] = hx(k, d) = q[d];
      for (int d = 0; d < Dim; ++d) {
        hu(k, d) = f ? field(d, xk) : 0.0;
        hn(k, d) = f ? 0.0 : n[d];
      }
      hp(k) = f ? pressure(xk) : 0.0;
      hV(k) = std::pow(dx, Dim);
      hd(k) = f ? 0.0 : layer_depth[k - n_fluid];
      hk(k) = f ? 0 : boundary;
    }
    Kokkos::deep_copy(x, hx);
    Kokkos::deep_copy(u, hu);
    Kokkos::deep_copy(normal, hn);
    Kokkos::deep_copy(volume, hV);
    Kokkos::deep_copy(depth, hd);
    Kokkos::deep_copy(p, hp);
    Kokkos::deep_copy(kind, hk);
    list = buildNeighborList(Space(), ConstPointView<Dim, Mem>(x), total, total, w.radius());
    nb = Neighborhood<Dim, Mem>(x, list);
  }
  /// The largest err(i, x_i) over interiorLayer(1), and how many particles that is.
  template <class Err> std::pair<double, std::size_t> worstOnLayer(const Err& err) const {
    auto hx = IsphTest::toHost(x);
    const auto rows = interiorLayer(1);
    double worst = 0.0;
    for (int i : rows) {
      double xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = hx(i, d);
      worst = std::max(worst, err(i, xi));
    }
    return {worst, rows.size()};
  }
  /// Layer particles with at least `fluid` fluid neighbours (the ones a fluid row can see), and not
  /// within one support of the lattice's edges (where the fit's neighbourhood is cut).
  std::vector<int> interiorLayer(int fluid) const {
    auto hx = IsphTest::toHost(x);
    auto hk = IsphTest::toHost(kind);
    auto off = IsphTest::toHost(list.offset);
    auto idx = IsphTest::toHost(list.index);
    std::vector<int> rows;
    for (int i = n_fluid; i < total; ++i) {
      int count = 0;
      for (size_t k = off(i); k < off(i + 1); ++k) count += hk(idx(k)) == 0;
      bool inside = true;
      const double lo = (-10 + 0.37) * dx + w.radius(), hi = (9 + 0.37) * dx - w.radius();
      for (int d = 0; d < Dim; ++d) inside = inside && hx(i, d) > lo && hx(i, d) < hi;
      if (count >= fluid && inside) rows.push_back(i);
    }
    return rows;
  }
};

/// u_d = quadratic in the coordinates along the plane, constant across it.
template <int Dim> double developed(int d, const double (&x)[Dim], const double (&n)[Dim]) {
  double s = 0.0, y[Dim];
  for (int a = 0; a < Dim; ++a) s += x[a] * n[a];
  for (int a = 0; a < Dim; ++a) y[a] = x[a] - s * n[a];
  double v = 0.3 + d;
  for (int a = 0; a < Dim; ++a) v += (0.7 - 0.2 * a + 0.1 * d) * y[a] + (1.3 + 0.4 * a - 0.3 * d) * y[a] * y[(a + 1) % Dim];
  return v;
}

template <class Space, int Dim> void checkOutflowVelocity(const double (&n)[Dim]) {
  using Mem = typename Space::memory_space;
  double nn[Dim], len = 0.0;
  for (int d = 0; d < Dim; ++d) len += n[d] * n[d];
  for (int d = 0; d < Dim; ++d) nn[d] = n[d] / std::sqrt(len);
  CutLattice<Space, Dim> c(
      n, 3, [&](int d, const double(&x)[Dim]) { return developed<Dim>(d, x, nn); }, [](const double(&)[Dim]) { return 0.0; });
  const double band = openBand(c.w);
  for (int b = 0; b < open_bands; ++b)  // as Discretization::extrapolateOutflowVelocity, one rank
    extrapolateOutflow(Space(), c.nb, c.n_fluid, c.w, Kokkos::View<const int*, Mem>(c.kind), ConstScalarView<Mem>(c.depth), ConstPointView<Dim, Mem>(c.normal),
                       b * band, (b + 1) * band, c.u);
  auto hu = IsphTest::toHost(c.u);
  const auto [worst, count] = c.worstOnLayer([&](int i, const double(&xi)[Dim]) {
    double e = 0.0;
    for (int d = 0; d < Dim; ++d) e = std::max(e, std::abs(hu(i, d) - developed<Dim>(d, xi, nn)));
    return e;
  });
  ASSERT_GT(count, 10u);
  EXPECT_LT(worst, 1e-10) << "the outflow's velocity continues a developed (along-plane quadratic) field, " << count << " particles";
}

template <class Space, int Dim> void checkInflowPressure(const double (&n)[Dim]) {
  using Mem = typename Space::memory_space;
  auto linear = [](const double(&x)[Dim]) {
    double v = 2.0;
    for (int d = 0; d < Dim; ++d) v += (1.0 + 0.5 * d) * x[d];
    return v;
  };
  CutLattice<Space, Dim> c(
      n, 2, [](int, const double(&)[Dim]) { return 0.0; }, linear);
  const double band = openBand(c.w);
  for (int b = 0; b < open_bands; ++b)  // as Discretization::extrapolateInflowPressure, one rank
    extrapolateInflowPressure(Space(), c.nb, c.n_fluid, c.w, Kokkos::View<const int*, Mem>(c.kind), ConstScalarView<Mem>(c.depth), b * band, (b + 1) * band,
                              c.p);
  auto hp = IsphTest::toHost(c.p);
  const auto [worst, count] = c.worstOnLayer([&](int i, const double(&xi)[Dim]) { return std::abs(hp(i) - linear(xi)); });
  ASSERT_GT(count, 10u);
  EXPECT_LT(worst, 1e-10) << "the inflow's pressure continues a linear field through every depth, " << count << " particles";
}

}  // namespace

template <class Space> class OpenBoundaryTest : public ::testing::Test {};
TYPED_TEST_SUITE(OpenBoundaryTest, IsphTest::Spaces);

TYPED_TEST(OpenBoundaryTest, OutflowVelocityContinuesADevelopedFlow) {
  checkOutflowVelocity<TypeParam, 2>({-1.0, 0.0});
  checkOutflowVelocity<TypeParam, 2>({-1.0, 0.4});
  checkOutflowVelocity<TypeParam, 3>({0.0, -1.0, 0.0});
  checkOutflowVelocity<TypeParam, 3>({0.3, -1.0, 0.2});
}

TYPED_TEST(OpenBoundaryTest, InflowPressureContinuesALinearField) {
  checkInflowPressure<TypeParam, 2>({1.0, 0.0});
  checkInflowPressure<TypeParam, 2>({1.0, -0.3});
  checkInflowPressure<TypeParam, 3>({0.0, 1.0, 0.0});
  checkInflowPressure<TypeParam, 3>({0.2, 1.0, -0.4});
}

TEST(PlaneTangents, AreOrthonormalAndInThePlane) {
  for (const auto& v : std::vector<std::array<double, 3>>{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {0.3, -0.8, 0.52}, {1, 1, 1}}) {
    double n[3], len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), t[2][3];
    for (int d = 0; d < 3; ++d) n[d] = v[d] / len;
    planeTangents<3>(n, t);
    auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    EXPECT_NEAR(dot(t[0], t[0]), 1.0, 1e-14);
    EXPECT_NEAR(dot(t[1], t[1]), 1.0, 1e-14);
    EXPECT_NEAR(dot(t[0], t[1]), 0.0, 1e-14);
    EXPECT_NEAR(dot(t[0], n), 0.0, 1e-14);
    EXPECT_NEAR(dot(t[1], n), 0.0, 1e-14);
  }
}
