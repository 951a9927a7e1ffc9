// SPDX-License-Identifier: BSD-3-Clause
// Two fluids' kernels (kernels/VariableCoefficientRows, DensityWeightedGradient, PhaseProperties,
// SmoothedColour, InterfaceCurvature, ContactAngle, DropletSums) against what they must compute, on every backend.
#include "Discretization.hpp"
#include "WallBand.hpp"
#include <kernels/ContactAngle.hpp>
#include <kernels/DensityWeightedGradient.hpp>
#include <kernels/DropletSums.hpp>
#include <kernels/InterfaceCurvature.hpp>
#include <kernels/PhaseProperties.hpp>
#include <kernels/SmoothedColour.hpp>
#include <kernels/VariableCoefficientRows.hpp>
#include <cmath>
#include <vector>

using namespace Isph;

namespace {

template <class Space> class Multiphase : public ::testing::Test {};
TYPED_TEST_SUITE(Multiphase, IsphTest::Spaces);

constexpr double twoPi = 2.0 * M_PI;
double rho(const std::array<double, 2>& x) {
  return 1.0 + 0.5 * std::sin(twoPi * x[0]) * std::cos(twoPi * x[1]);
}
double f(const std::array<double, 2>& x) {
  return std::sin(twoPi * x[0]) + std::cos(twoPi * x[1]);
}
/// rho0 div((1/rho) grad f) with rho0 = 1, exactly
double divBetaGrad(const std::array<double, 2>& x) {
  const double s = std::sin(twoPi * x[0]), c = std::cos(twoPi * x[0]), sy = std::sin(twoPi * x[1]), cy = std::cos(twoPi * x[1]);
  const double r = 1.0 + 0.5 * s * cy, rx = 0.5 * twoPi * c * cy, ry = -0.5 * twoPi * s * sy;
  const double fx = twoPi * c, fy = -twoPi * sy, fxx = -twoPi * twoPi * s, fyy = -twoPi * twoPi * cy;
  return (fxx + fyy) / r - (rx * fx + ry * fy) / (r * r);
}

/// Largest |rows . f - exact| over the rows, for the pressure rows of rho(x), and the largest
/// relative difference of the weighted gradient from (1/rho) grad f.
template <class Space> std::pair<double, double> variableErrors(int m) {
  using Mem = typename Space::memory_space;
  IsphTest::Discretization<Space, 2> d(m, 0.25);
  const auto a = d.coefficients();
  const auto density = d.field(rho), fv = d.field(f);
  ScalarView<Mem> mu("Isph::Test::mu", d.total), pr("Isph::Test::poissonRows", a.extent(0));
  Kokkos::deep_copy(mu, 1.0);
  variableCoefficientRows(Space(), d.nb, ConstScalarView<Mem>(density), ConstScalarView<Mem>(mu), 1.0, 1.0, a, pr);
  PointView<2, Mem> g("Isph::Test::g", d.n);
  densityWeightedGradient(Space(), d.nb, d.w, d.V(), d.cG(), ConstScalarView<Mem>(density), 1.0, ConstScalarView<Mem>(fv), g);
  const auto hp = IsphTest::toHost(pr);
  const auto hf = IsphTest::toHost(fv);
  const auto hg = IsphTest::toHost(g);
  const auto off = IsphTest::toHost(d.list.offset);
  const auto idx = IsphTest::toHost(d.list.index);
  const auto x = d.hostPositions();
  double e_rows = 0.0, e_grad = 0.0;
  for (int i = 0; i < d.n; ++i) {
    double s = 0.0;
    for (size_t k = off(i); k < off(i + 1); ++k) s += hp(k) * hf(idx(k));
    const std::array<double, 2> p{x(i, 0), x(i, 1)};
    e_rows = std::max(e_rows, std::abs(s - divBetaGrad(p)) / (twoPi * twoPi));
    const double gx = twoPi * std::cos(twoPi * p[0]) / rho(p), gy = -twoPi * std::sin(twoPi * p[1]) / rho(p);
    e_grad = std::max(e_grad, std::hypot(hg(i, 0) - gx, hg(i, 1) - gy) / twoPi);
  }
  return {e_rows, e_grad};
}

template <class Space, class Mem> void pointsToImages(const Kokkos::View<int*, Mem>& source, int n, const PointView<2, Mem>& f) {
  Kokkos::parallel_for(
      "Isph::Test::pointsToImages", Kokkos::RangePolicy<Space>(0, source.extent(0)), KOKKOS_LAMBDA(int k) {
        for (int d = 0; d < 2; ++d) f(n + k, d) = f(source(k), d);
      });
}

}  // namespace

TYPED_TEST(Multiphase, UniformFluidsScaleTheLaplacianRows) {
  using Mem = typename TypeParam::memory_space;
  IsphTest::Discretization<TypeParam, 2> d(16, 0.3);
  const auto a = d.coefficients();
  ScalarView<Mem> vr("Isph::Test::velocityRows", a.extent(0)), pr("Isph::Test::poissonRows", a.extent(0));
  Kokkos::deep_copy(vr, a);
  ScalarView<Mem> density("Isph::Test::rho", d.total), mu("Isph::Test::mu", d.total);
  Kokkos::deep_copy(density, 4.0);
  Kokkos::deep_copy(mu, 0.6);
  variableCoefficientRows(TypeParam(), d.nb, ConstScalarView<Mem>(density), ConstScalarView<Mem>(mu), 2.0, 0.5, vr, pr);
  const auto ha = IsphTest::toHost(a), hv = IsphTest::toHost(vr), hp = IsphTest::toHost(pr);
  double worst = 0.0, scale = 0.0;
  for (size_t k = 0; k < ha.extent(0); ++k) {
    worst = std::max({worst, std::abs(hv(k) - ha(k) * 0.6 / (4.0 * 0.5)), std::abs(hp(k) - ha(k) * 2.0 / 4.0)});
    scale = std::max(scale, std::abs(ha(k)));
  }
  EXPECT_LT(worst, 1e-13 * scale) << "velocity rows mu / (rho nu0), pressure rows rho0 / rho, diagonals the rows' sums";
}

TYPED_TEST(Multiphase, VariableCoefficientsConverge) {
  const auto [r32, g32] = variableErrors<TypeParam>(32);
  const auto [r64, g64] = variableErrors<TypeParam>(64);
  const double p_rows = std::log2(r32 / r64), p_grad = std::log2(g32 / g64);
  std::printf("  rho0 div((1/rho) grad f): max error %.3e -> %.3e (order %.2f); (1/rho) grad f: %.3e -> %.3e (order %.2f)\n", r32, r64, p_rows, g32, g64,
              p_grad);
  EXPECT_GT(p_rows, 0.9) << "the pair means' rows are first order in a smooth coefficient at least";
  EXPECT_GT(p_grad, 0.9);
  EXPECT_LT(r64, 0.05);
}

TYPED_TEST(Multiphase, SmoothedColourKeepsConstantsAndPropertiesInterpolate) {
  using Mem = typename TypeParam::memory_space;
  IsphTest::Discretization<TypeParam, 2> d(16, 0.3);
  ScalarView<Mem> c("Isph::Test::c", d.total), out("Isph::Test::cs", d.n), rho("Isph::Test::rho", d.n), mu("Isph::Test::mu", d.n);
  Kokkos::deep_copy(c, 0.75);
  smoothedColour(TypeParam(), d.nb, d.w, d.V(), ConstScalarView<Mem>(c), out);
  FluidPair fp;
  fp.density[1] = 5.0;
  fp.viscosity[0] = 0.2;
  fp.viscosity[1] = 1.0;
  phaseProperties(TypeParam(), d.n, fp, ConstScalarView<Mem>(out), rho, mu);
  const auto h = IsphTest::toHost(out), hr = IsphTest::toHost(rho), hm = IsphTest::toHost(mu);
  for (int i = 0; i < d.n; ++i) {
    EXPECT_NEAR(h(i), 0.75, 1e-14);
    EXPECT_NEAR(hr(i), 4.0, 1e-13);
    EXPECT_NEAR(hm(i), 0.8, 1e-13);
  }
}

TYPED_TEST(Multiphase, ShiftAlongTheInterfaceOnly) {
  using Mem = typename TypeParam::memory_space;
  PointView<2, Mem> unit("Isph::Test::unit", 3), shift("Isph::Test::shift", 3);
  auto hu = Kokkos::create_mirror_view(unit);
  auto hs = Kokkos::create_mirror_view(shift);
  const double c = std::sqrt(0.5);
  hu(0, 0) = c, hu(0, 1) = c;      // an interface normal along the diagonal
  hu(1, 0) = 0.0, hu(1, 1) = 0.0;  // no normal: away from the interface
  hu(2, 0) = 1.0, hu(2, 1) = 0.0;
  for (int i = 0; i < 3; ++i) hs(i, 0) = 0.3, hs(i, 1) = -0.1;
  Kokkos::deep_copy(unit, hu);
  Kokkos::deep_copy(shift, hs);
  shiftAlongInterface<TypeParam, 2>(TypeParam(), 3, unit, shift);
  Kokkos::deep_copy(hs, shift);
  EXPECT_NEAR(hs(0, 0) * c + hs(0, 1) * c, 0.0, 1e-15) << "no component along the normal";
  EXPECT_NEAR(hs(0, 0) - hs(0, 1), 0.4, 1e-15) << "the tangential component kept";
  EXPECT_EQ(hs(1, 0), 0.3);
  EXPECT_EQ(hs(1, 1), -0.1);
  EXPECT_EQ(hs(2, 0), 0.0);
  EXPECT_EQ(hs(2, 1), -0.1);
}

/// A smooth colour circle (tanh profile, width 0.02, R = 0.25) at 64 across: the curvature in the
/// band is 1/R to 2% and the force points into the droplet with sigma kappa |grad c~|.
TYPED_TEST(Multiphase, CurvatureOfACircle) {
  using Mem = typename TypeParam::memory_space;
  const double R = 0.25;
  IsphTest::Discretization<TypeParam, 2> d(64, 0.1);
  const auto c = d.field([&](const std::array<double, 2>& x) { return 0.5 * (1.0 - std::tanh((std::hypot(x[0] - 0.5, x[1] - 0.5) - R) / 0.02)); });
  ScalarView<Mem> cs("Isph::Test::cs", d.total), k("Isph::Test::k", d.total), kbar("Isph::Test::kbar", d.n);
  smoothedColour(TypeParam(), d.nb, d.w, d.V(), ConstScalarView<Mem>(c), cs);
  Isph::copyToImages(TypeParam(), d.points.source, d.n, cs);
  PointView<2, Mem> n("Isph::Test::n", d.total), unit("Isph::Test::unit", d.total), a("Isph::Test::a", d.n);
  correctedGradient(TypeParam(), d.nb, d.w, d.V(), d.cG(), ConstScalarView<Mem>(cs), n);
  pointsToImages<TypeParam>(d.points.source, d.n, n);
  unitNormals<TypeParam, 2>(TypeParam(), d.total, d.w.h, 1e-4, n, unit);
  interfaceCurvature(TypeParam(), d.nb, d.w, d.V(), d.cG(), ConstPointView<2, Mem>(unit), k);
  Isph::copyToImages(TypeParam(), d.points.source, d.n, k);
  surfaceTensionForce(TypeParam(), d.nb, d.w, d.V(), ConstPointView<2, Mem>(n), ConstScalarView<Mem>(k), ConstPointView<2, Mem>(n), 2.0, kbar, a);
  const auto hk = IsphTest::toHost(kbar), hc = IsphTest::toHost(cs);
  const auto ha = IsphTest::toHost(a), hn = IsphTest::toHost(n);
  const auto x = d.hostPositions();
  double sum = 0.0, count = 0.0, worst_dir = 0.0;
  for (int i = 0; i < d.n; ++i) {
    if (hc(i) < 0.1 || hc(i) > 0.9) continue;
    sum += hk(i);
    count += 1.0;
    const double ex = 0.5 - x(i, 0), ey = 0.5 - x(i, 1), e = std::hypot(ex, ey);
    const double an = std::hypot(ha(i, 0), ha(i, 1));
    worst_dir = std::max(worst_dir, 1.0 - (ha(i, 0) * ex + ha(i, 1) * ey) / (an * e));
    EXPECT_NEAR(an, 2.0 * hk(i) * std::hypot(hn(i, 0), hn(i, 1)), 1e-12 * an);
  }
  const double mean = sum / count;
  std::printf("  circle R = 0.25, 64 across: mean curvature in the band %.5f (1/R = 4), %g particles, worst direction 1 - cos %.2e\n", mean, count, worst_dir);
  EXPECT_NEAR(mean, 1.0 / R, 0.02 / R);
  EXPECT_LT(worst_dir, 1e-2) << "the force points into the droplet";
}

/// The second fluid's sums of a smooth disc (a profile c = (1 - tanh((r - R) / w)) / 2 resolved by
/// the lattice: R = 0.25, w = 0.04, moving at (0.1, 0.2)): the volume its integral pi R^2 + pi^3
/// w^2 / 12, the centroid its centre, the mean velocity the disc's, and the interface measure
/// sum V |grad c| (the corrected gradient) its perimeter 2 pi R (the co-area formula: the level
/// sets' mean length). The kernel-sum volumes of the unit box add up to A, not 1 (0.7% less
/// here): the sums are compared per A.
TYPED_TEST(Multiphase, SecondFluidSumsOfADisc) {
  using Mem = typename TypeParam::memory_space;
  const double R = 0.25, w = 0.04;
  IsphTest::Discretization<TypeParam, 2> d(64, 0.1);
  const auto c = d.field([&](const std::array<double, 2>& x) { return 0.5 * (1.0 - std::tanh((std::hypot(x[0] - 0.5, x[1] - 0.4) - R) / w)); });
  PointView<2, Mem> n("Isph::Test::n", d.total), u("Isph::Test::u", d.total);
  correctedGradient(TypeParam(), d.nb, d.w, d.V(), d.cG(), ConstScalarView<Mem>(c), n);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<TypeParam>(0, d.total), KOKKOS_LAMBDA(int i) {
        u(i, 0) = 0.1;
        u(i, 1) = 0.2;
      });
  const auto s = secondFluidSums(TypeParam(), d.n, ConstPointView<2, Mem>(d.points.x), ConstPointView<2, Mem>(u), d.V(), ConstScalarView<Mem>(c),
                                 ConstPointView<2, Mem>(n));
  const auto hV = IsphTest::toHost(d.V());
  double A = 0.0;
  for (int i = 0; i < d.n; ++i) A += hV(i);
  const double volume = M_PI * R * R + std::pow(M_PI, 3) * w * w / 12.0;
  std::printf("  disc R = 0.25: volume %.6f (%.6f), interface %.5f (2 pi R %.5f), per A = %.6f\n", s.volume / A, volume, s.interface / A, 2.0 * M_PI * R, A);
  EXPECT_NEAR(s.volume / A, volume, 2e-3 * volume);
  EXPECT_NEAR(s.x[0] / s.volume, 0.5, 1e-3);
  EXPECT_NEAR(s.x[1] / s.volume, 0.4, 1e-3);
  EXPECT_NEAR(s.u[0] / s.volume, 0.1, 1e-12);
  EXPECT_NEAR(s.u[1] / s.volume, 0.2, 1e-12);
  EXPECT_NEAR(s.interface / A, 2.0 * M_PI * R, 0.005 * 2.0 * M_PI * R) << "the co-area formula: the mean length of the level sets";
}

/// Buoyancy with the first fluid's hydrostatic pressure taken out: nothing in the first fluid,
/// (rho1 / rho - 1) g upwards elsewhere.
TYPED_TEST(Multiphase, BuoyancyIsZeroInTheFirstFluid) {
  using Mem = typename TypeParam::memory_space;
  ScalarView<Mem> rho("Isph::Test::rho", 3);
  PointView<2, Mem> a("Isph::Test::a", 3);
  auto hr = Kokkos::create_mirror_view(rho);
  hr(0) = 1000.0, hr(1) = 100.0, hr(2) = 2000.0;
  Kokkos::deep_copy(rho, hr);
  Kokkos::deep_copy(a, 1.0);
  addBuoyancy<TypeParam, 2>(TypeParam(), 3, 1000.0, 0.98, ConstScalarView<Mem>(rho), a);
  const auto ha = IsphTest::toHost(a);
  EXPECT_EQ(ha(0, 1), 1.0);
  EXPECT_NEAR(ha(1, 1), 1.0 + 9.0 * 0.98, 1e-13) << "a light fluid rises";
  EXPECT_NEAR(ha(2, 1), 1.0 - 0.5 * 0.98, 1e-13) << "a heavy one sinks";
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ha(i, 0), 1.0);
}

/// Per row of d: whether any of its neighbours (itself included) has this kind.
template <class Space, class HostKinds> std::vector<bool> neighbourOfKind(const IsphTest::Discretization<Space, 2>& d, const HostKinds& hk, int kind) {
  const auto off = IsphTest::toHost(d.list.offset);
  const auto idx = IsphTest::toHost(d.list.index);
  std::vector<bool> has(d.n, false);
  for (int i = 0; i < d.n; ++i)
    for (size_t k = off(i); k < off(i + 1); ++k) has[i] = has[i] || hk(idx(k)) == kind;
  return has;
}

TYPED_TEST(Multiphase, WallsShowTheFluidsColour) {
  using Mem = typename TypeParam::memory_space;
  IsphTest::Discretization<TypeParam, 2> d(16, 0.3);
  PointView<2, Mem> normal;
  const auto kind = IsphTest::wallBand(d, normal);
  const auto c = d.field([](const std::array<double, 2>& x) { return x[1] < 0.2 ? 0.0 : 0.75; });  // walls carry another colour
  ScalarView<Mem> smooth("Isph::Test::smooth", d.n), own("Isph::Test::own", d.n);
  wallColour(TypeParam(), d.nb, d.w, Kokkos::View<const int*, Mem>(kind), d.V(), ConstScalarView<Mem>(c), smooth, own);
  const auto hs = IsphTest::toHost(smooth), ho = IsphTest::toHost(own);
  const auto x = d.hostPositions();
  const auto hk = IsphTest::toHost(kind);
  const auto fluid_near = neighbourOfKind(d, hk, 0);
  int walls_reached = 0;
  for (int i = 0; i < d.n; ++i) {
    if (hk(i) != 0 && !fluid_near[i]) {  // deep in the wall: no fluid in reach, its own colour
      EXPECT_EQ(hs(i), 0.0);
      continue;
    }
    walls_reached += hk(i) == 1 ? 1 : 0;
    EXPECT_NEAR(hs(i), 0.75, 1e-14) << "c~ over the fluid only, on fluid and wall rows (y = " << x(i, 1) << ")";
    EXPECT_NEAR(ho(i), 0.75, 1e-14) << "the force's colour: the particles' own, the walls' carried from the fluid";
  }
  EXPECT_GT(walls_reached, 16) << "wall rows within reach of the fluid were checked";
}

TYPED_TEST(Multiphase, ContactAngleTurnsTheNormalsNearWalls) {
  using Mem = typename TypeParam::memory_space;
  IsphTest::Discretization<TypeParam, 2> d(16, 0.3);
  PointView<2, Mem> normal;
  const auto kind = IsphTest::wallBand(d, normal);
  // a vertical interface with the second fluid on its left: the unit normal (into it) is -x
  PointView<2, Mem> unit("Isph::Test::unit", d.total);
  auto hu = Kokkos::create_mirror_view(unit);
  for (int i = 0; i < d.total; ++i) hu(i, 0) = -1.0, hu(i, 1) = 0.0;
  Kokkos::deep_copy(unit, hu);
  const double theta = M_PI / 3.0;
  imposeContactAngle<TypeParam, 2>(TypeParam(), d.nb, d.n, std::cos(theta), std::sin(theta), Kokkos::View<const int*, Mem>(kind),
                                   ConstPointView<2, Mem>(normal), unit);
  Kokkos::deep_copy(hu, unit);
  const auto hk = IsphTest::toHost(kind);
  const auto wall_near = neighbourOfKind(d, hk, 1);
  int turned = 0;
  for (int i = 0; i < d.n; ++i) {
    if (hk(i) == 1) continue;
    if (wall_near[i]) {  // -n^ = cos(theta) (0, 1) + sin(theta) (1, 0): out of the second fluid, 60 degrees from the wall
      ++turned;
      EXPECT_NEAR(hu(i, 0), -std::sin(theta), 1e-14);
      EXPECT_NEAR(hu(i, 1), -std::cos(theta), 1e-14);
    } else {
      EXPECT_EQ(hu(i, 0), -1.0) << "no wall neighbour: the normal is the colour's own";
      EXPECT_EQ(hu(i, 1), 0.0);
    }
  }
  EXPECT_GT(turned, 16);
}
