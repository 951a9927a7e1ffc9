// SPDX-License-Identifier: BSD-3-Clause
// The pairwise surface force (kernels/PairwiseForce.hpp) on every backend: the tension its pairs'
// stress carries across a flat interface, Young's law in the walls' energy, and the balance of its
// isotropic part by the step's own (1/rho) grad.
#include "Discretization.hpp"
#include "WallBand.hpp"
#include <kernels/DensityWeightedGradient.hpp>
#include <kernels/PairwiseForce.hpp>
#include <cmath>
#include <cstdio>

using namespace Isph;

namespace {

template <class Space> class Pairwise : public ::testing::Test {};
TYPED_TEST_SUITE(Pairwise, IsphTest::Spaces);

/// The flat interfaces y = 0.25 and 0.75 of the 32-lattice (colour 1 between them), per length:
/// the tension sum_i V_i (sigma_xx - sigma_yy)_i from the kernel and from the pairs on the host,
/// and the pairs' energy across them, sum over cross pairs of s int_r^H cos(3 pi r' / 2H) dr'.
struct Flat {
  double tension, host_tension, energy;
};
template <class Space> Flat flatInterfaces(const IsphTest::Discretization<Space, 2>& d, double s) {
  using Mem = typename Space::memory_space;
  const double H = d.w.radius(), k = 1.5 * M_PI / H;
  const auto c = d.field([&](const std::array<double, 2>& x) { return x[1] > 0.25 && x[1] < 0.75 ? 1.0 : 0.0; });
  Kokkos::View<int*, Mem> fluid("Isph::Test::kind", d.total);
  PointView<2, Mem> stress[2] = {PointView<2, Mem>("Isph::Test::sx", d.n), PointView<2, Mem>("Isph::Test::sy", d.n)};
  pairStress(Space(), d.nb, H, s, Kokkos::View<const int*, Mem>(fluid), ConstScalarView<Mem>(c), d.V(), stress);
  const auto sx = IsphTest::toHost(stress[0]), sy = IsphTest::toHost(stress[1]);
  const auto V = IsphTest::toHost(d.volume), hc = IsphTest::toHost(c);
  const auto x = d.hostPositions();
  const auto off = IsphTest::toHost(d.list.offset);
  const auto idx = IsphTest::toHost(d.list.index);
  Flat f{0.0, 0.0, 0.0};
  for (int i = 0; i < d.n; ++i) {
    f.tension += V(i) * (sx(i, 0) - sy(i, 1));
    for (size_t m = off(i); m < off(i + 1); ++m) {  // -(1/2) sum_j F_ij (x) r_ij, F_ij = s cos(k r) r_ij / r, over cross pairs
      const int j = idx(m);
      const double rx = x(i, 0) - x(j, 0), ry = x(i, 1) - x(j, 1), r = std::hypot(rx, ry);
      if (r == 0.0 || r >= H || (hc(i) > 0.5) == (hc(j) > 0.5)) continue;
      f.host_tension -= 0.5 * s * std::cos(k * r) / r * (rx * rx - ry * ry);
      f.energy += 0.5 * s / k * (-1.0 - std::sin(k * r));  // each pair seen from both ends
    }
  }
  f.tension *= 0.5, f.host_tension *= 0.5, f.energy *= 0.5;  // two interfaces of length 1
  return f;
}

TYPED_TEST(Pairwise, AFlatInterfaceCarriesTheTension) {
  IsphTest::Discretization<TypeParam, 2> d(32, 0.0);
  const double sigma = 1.0, s = sigma / pairwiseLambda(2, d.w.radius(), 1.0 / (32.0 * 32.0));
  EXPECT_LT(s, 0.0) << "sigma > 0 asks pairs that repel beyond H/3";
  const Flat f = flatInterfaces(d, s);
  EXPECT_NEAR(f.tension, f.host_tension, 1e-12) << "the kernel's stress is the pairs' virial";
  std::printf("  flat interface along the lattice's axis, 32 across: tension %.4f sigma, energy %.4f sigma\n", f.tension, f.energy);
  // the lattice's energy along its axis is 0.955 sigma (its mean over directions within 0.2% of
  // lambda's continuum); its virial tension 0.844 (0.918 over directions, 1.046 on the diagonal)
  EXPECT_NEAR(f.energy, 0.955 * sigma, 0.01 * sigma);
  EXPECT_GT(f.tension, 0.8 * sigma);
  EXPECT_LT(f.tension, 0.9 * sigma);
}

/// Young's law: the walls' energy density summed over the fluid is -cos(theta) times the fluid
/// pairs' energy across the same planes (the wall band below y = 0.2, the second fluid above).
TYPED_TEST(Pairwise, TheWallsEnergyIsYoungs) {
  using Mem = typename TypeParam::memory_space;
  IsphTest::Discretization<TypeParam, 2> d(32, 0.0);
  PointView<2, Mem> normal;
  const auto wall = IsphTest::wallBand(d, normal);
  const double H = d.w.radius(), k = 1.5 * M_PI / H, s = 1.0 / pairwiseLambda(2, H, 1.0 / (32.0 * 32.0)), theta = 2.0 * M_PI / 3.0;
  ScalarView<Mem> phi("Isph::Test::phi", d.n);
  wallEnergy(TypeParam(), d.nb, d.n, H, -s * std::cos(theta), Kokkos::View<const int*, Mem>(wall), d.V(), phi);
  const auto hp = IsphTest::toHost(phi), V = IsphTest::toHost(d.volume);
  const auto hk = IsphTest::toHost(wall);
  const auto x = d.hostPositions();
  const auto off = IsphTest::toHost(d.list.offset);
  const auto idx = IsphTest::toHost(d.list.index);
  double walls = 0.0, pairs = 0.0;  // the band's face y = 0.2 (its images across y = 1 are not walls)
  for (int i = 0; i < d.n; ++i) {
    if (hk(i) != 0) continue;
    walls += V(i) * hp(i);
    for (size_t m = off(i); m < off(i + 1); ++m) {
      const int j = idx(m);
      const double r = std::hypot(x(i, 0) - x(j, 0), x(i, 1) - x(j, 1));
      if (hk(j) == 1 && r < H) pairs += s / k * (-1.0 - std::sin(k * r));
    }
  }
  EXPECT_NEAR(walls, -std::cos(theta) * pairs, 1e-12 * std::abs(pairs)) << "sigma_w2 - sigma_w1 = -sigma cos(theta)";
  EXPECT_NEAR(pairs, 0.955, 0.01) << "the lattice's energy per length, in sigma";
  EXPECT_GT(walls, 0.0) << "a 120-degree wall repels the second fluid";
}

TYPED_TEST(Pairwise, TheIsotropicStressIsTheStepsPressureGradient) {
  using Mem = typename TypeParam::memory_space;
  IsphTest::Discretization<TypeParam, 2> d(24, 0.3);
  const auto pi = d.field([](const std::array<double, 2>& x) { return std::sin(2.0 * M_PI * x[0]) * std::cos(4.0 * M_PI * x[1]) + 3.0; });
  const auto rho = d.field([](const std::array<double, 2>& x) { return x[1] < 0.5 ? 1.0 : 10.0; });
  PointView<2, Mem> stress[2] = {PointView<2, Mem>("Isph::Test::sx", d.total), PointView<2, Mem>("Isph::Test::sy", d.total)};
  const auto sx = stress[0], sy = stress[1];
  Kokkos::parallel_for(
      "Isph::Test::isotropic", Kokkos::RangePolicy<TypeParam>(0, d.total), KOKKOS_LAMBDA(int i) {
        sx(i, 0) = sy(i, 1) = -pi(i);
        sx(i, 1) = sy(i, 0) = 0.0;
      });
  PointView<2, Mem> a("Isph::Test::a", d.n), g("Isph::Test::g", d.n);
  stressDivergence(TypeParam(), d.nb, d.n, d.w, d.V(), d.cG(), ConstScalarView<Mem>(rho), stress, a);
  const double rho0 = 2.0;
  densityWeightedGradient(TypeParam(), d.nb, d.w, d.V(), d.cG(), ConstScalarView<Mem>(rho), rho0, ConstScalarView<Mem>(pi), g);
  const auto ha = IsphTest::toHost(a), hg = IsphTest::toHost(g);
  double largest = 0.0;
  for (int i = 0; i < d.n; ++i)
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(ha(i, k), -hg(i, k) / rho0, 1e-12 * (1.0 + std::abs(hg(i, k))));
      largest = std::max(largest, std::abs(ha(i, k)));
    }
  EXPECT_GT(largest, 1.0) << "a gradient was there to balance";
}

}  // namespace
