// SPDX-License-Identifier: BSD-3-Clause
// Convergence on a smooth periodic field, h = 1.5 dx, three resolutions: the corrected gradient
// and Laplacian are second order on the lattice and first order on a lattice perturbed by
// 0.25 dx, while the uncorrected Laplacian stops converging there (the reason the method exists).
#include "Discretization.hpp"
#include <cmath>
#include <cstdio>

using namespace Isph;

namespace {

struct Errors {
  double gradient, laplacian, standard_laplacian;
};

/// Relative RMS errors for f = prod_d sin(2 pi x_d) on the unit periodic box.
template <class Space, int Dim> Errors errors(int m, double chi) {
  IsphTest::Discretization<Space, Dim> disc(m, chi);
  const double k = 2.0 * M_PI;
  auto f = disc.field([&](const std::array<double, Dim>& x) {
    double s = 1.0;
    for (int d = 0; d < Dim; ++d) s *= std::sin(k * x[d]);
    return s;
  });
  auto g = IsphTest::toHost(disc.gradient(f));
  auto l = IsphTest::toHost(disc.laplacian(f));
  auto ls = IsphTest::toHost(disc.laplacian(f, false));
  auto x = disc.hostPositions();
  double eg = 0, ng = 0, el = 0, nl = 0, es = 0;
  for (int i = 0; i < disc.n; ++i) {
    double fi = 1.0;
    for (int d = 0; d < Dim; ++d) fi *= std::sin(k * x(i, d));
    for (int d = 0; d < Dim; ++d) {
      double gd = k * std::cos(k * x(i, d));
      for (int e = 0; e < Dim; ++e)
        if (e != d) gd *= std::sin(k * x(i, e));
      eg += (g(i, d) - gd) * (g(i, d) - gd);
      ng += gd * gd;
    }
    const double li = -Dim * k * k * fi;
    el += (l(i) - li) * (l(i) - li);
    es += (ls(i) - li) * (ls(i) - li);
    nl += li * li;
  }
  return {std::sqrt(eg / ng), std::sqrt(el / nl), std::sqrt(es / nl)};
}

struct Study {
  Errors coarse, fine;
  double gradient_order, laplacian_order, standard_order;
};

template <class Space, int Dim> Study study(const int (&m)[3], double chi) {
  Errors e[3];
  for (int r = 0; r < 3; ++r) e[r] = errors<Space, Dim>(m[r], chi);
  const double span = std::log(double(m[2]) / m[0]);
  Study s{e[0], e[2], std::log(e[0].gradient / e[2].gradient) / span, std::log(e[0].laplacian / e[2].laplacian) / span,
          std::log(e[0].standard_laplacian / e[2].standard_laplacian) / span};
  for (int r = 0; r < 3; ++r)
    std::printf("  %dD chi=%.2f m=%3d  grad %.3e  lap %.3e  uncorrected lap %.3e\n", Dim, chi, m[r], e[r].gradient, e[r].laplacian, e[r].standard_laplacian);
  std::printf("  %dD chi=%.2f orders: grad %.2f  lap %.2f  uncorrected lap %.2f\n", Dim, chi, s.gradient_order, s.laplacian_order, s.standard_order);
  return s;
}

}  // namespace

template <class Space> class ConvergenceTest : public ::testing::Test {};
TYPED_TEST_SUITE(ConvergenceTest, IsphTest::Spaces);

TYPED_TEST(ConvergenceTest, SecondOrderOnTheLattice2D) {
  const auto s = study<TypeParam, 2>({16, 32, 64}, 0.0);
  EXPECT_GE(s.gradient_order, 1.8);
  EXPECT_GE(s.laplacian_order, 1.8);
}
TYPED_TEST(ConvergenceTest, SecondOrderOnTheLattice3D) {
  const auto s = study<TypeParam, 3>({8, 16, 32}, 0.0);
  EXPECT_GE(s.gradient_order, 1.8);
  EXPECT_GE(s.laplacian_order, 1.8);
}
TYPED_TEST(ConvergenceTest, CorrectedConvergesOnDisorderUncorrectedDoesNot2D) {
  const auto s = study<TypeParam, 2>({16, 32, 64}, 0.25);
  EXPECT_GE(s.gradient_order, 0.9);
  EXPECT_GE(s.laplacian_order, 0.9);
  EXPECT_LT(s.standard_order, 0.2) << "the uncorrected Laplacian should not converge on a disordered set";
  EXPECT_GT(s.fine.standard_laplacian, 10.0 * s.fine.laplacian);
}
TYPED_TEST(ConvergenceTest, CorrectedConvergesOnDisorderUncorrectedDoesNot3D) {
  const auto s = study<TypeParam, 3>({8, 16, 32}, 0.25);
  EXPECT_GE(s.gradient_order, 0.9);
  EXPECT_GE(s.laplacian_order, 0.9);
  EXPECT_LT(s.standard_order, 0.2) << "the uncorrected Laplacian should not converge on a disordered set";
  EXPECT_GT(s.fine.standard_laplacian, 10.0 * s.fine.laplacian);
}
