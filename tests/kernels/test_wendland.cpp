// SPDX-License-Identifier: BSD-3-Clause
// Kernel normalisation by quadrature, derivative against finite differences, compact support.
#include <kernels/WendlandC2.hpp>
#include <kernels/WendlandC4.hpp>
#include <gtest/gtest.h>

namespace {

template <int Dim, class K> double integral(const K& w) {
  // composite Simpson on [0, 2h] of W(r) times the sphere's surface 2 pi r or 4 pi r^2
  const int n = 4000;
  const double a = 0.0, b = w.radius(), step = (b - a) / n;
  auto f = [&](double r) { return w.value(r) * (Dim == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r); };
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k) s += f(a + k * step) * (k % 2 ? 4.0 : 2.0);
  return s * step / 3.0;
}

template <class K> void checkKernel(const K& w) {
  EXPECT_EQ(w.value(w.radius()), 0.0);
  EXPECT_EQ(w.value(1.5 * w.radius()), 0.0);
  EXPECT_EQ(w.derivative(w.radius()), 0.0);
  EXPECT_EQ(w.derivative(0.0), 0.0);
  for (double q : {0.1, 0.5, 1.0, 1.5, 1.9}) {
    const double r = q * w.h, e = 1e-6 * w.h;
    const double fd = (w.value(r + e) - w.value(r - e)) / (2 * e);
    EXPECT_NEAR(w.derivative(r), fd, 1e-7 * std::abs(w.value(0.0)) / w.h) << "q = " << q;
    EXPECT_LT(w.derivative(r), 0.0);
  }
}

}  // namespace

TEST(Wendland, C2NormalisedIn2D) {
  for (double h : {0.01, 0.3, 2.0}) EXPECT_NEAR(integral<2>(Isph::WendlandC2<2>(h)), 1.0, 1e-10);
}
TEST(Wendland, C2NormalisedIn3D) {
  for (double h : {0.01, 0.3, 2.0}) EXPECT_NEAR(integral<3>(Isph::WendlandC2<3>(h)), 1.0, 1e-10);
}
TEST(Wendland, C4NormalisedIn2D) {
  for (double h : {0.01, 0.3, 2.0}) EXPECT_NEAR(integral<2>(Isph::WendlandC4<2>(h)), 1.0, 1e-10);
}
TEST(Wendland, C4NormalisedIn3D) {
  for (double h : {0.01, 0.3, 2.0}) EXPECT_NEAR(integral<3>(Isph::WendlandC4<3>(h)), 1.0, 1e-10);
}
TEST(Wendland, DerivativesAndSupport) {
  checkKernel(Isph::WendlandC2<2>(0.7));
  checkKernel(Isph::WendlandC2<3>(0.7));
  checkKernel(Isph::WendlandC4<2>(0.7));
  checkKernel(Isph::WendlandC4<3>(0.7));
}
