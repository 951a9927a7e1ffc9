// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): cost against error of the MLS operators of order m = 2, 3, 4 and of the
// corrected SPH operators (the method's second-order pair), on the same perturbed lattice
// (0.25 dx) in a periodic box with h = 1.5 dx, for f = prod_d sin(2 pi x_d): seconds per particle
// of the per-step setup (MLS: the fit; SPH: volumes and correction tensors), of one gradient and
// of the Laplacian's matrix rows, and the relative RMS errors of the gradient and the Laplacian.
// Median of repeats on the default execution space. With --csv, CSV rows on stdout instead.
//   mls_cost [--sides2 N,N,...] [--sides3 N,N,...] [--repeats R] [--tiny] [--csv]
#include <kernels/CorrectedGradient.hpp>
#include <kernels/CorrectedLaplacian.hpp>
#include <kernels/GradientCorrection.hpp>
#include <kernels/LaplacianCorrection.hpp>
#include <kernels/MlsGradient.hpp>
#include <kernels/MlsLaplacian.hpp>
#include <kernels/Volume.hpp>
#include "PeriodicPoints.hpp"
#include "Timing.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace Isph;
using Space = Kokkos::DefaultExecutionSpace;
using Mem = Space::memory_space;

namespace {

template <class F> double medianSeconds(int repeats, const F& f) {
  return IsphPerf::timeIt(repeats, f).median;
}

template <int Dim> struct Lattice : IsphPerf::PeriodicPoints<Dim> {
  ScalarView<Mem> V, f, lap, coeff;
  PointView<Dim, Mem> grad;
  explicit Lattice(int side) : IsphPerf::PeriodicPoints<Dim>(side) {
    const int total = this->total, n = this->n;
    V = ScalarView<Mem>("Isph::MlsCost::V", total);
    f = ScalarView<Mem>("Isph::MlsCost::f", total);
    lap = ScalarView<Mem>("Isph::MlsCost::lap", n);
    coeff = ScalarView<Mem>("Isph::MlsCost::coeff", this->list.numPairs());
    grad = PointView<Dim, Mem>("Isph::MlsCost::grad", n);
    const auto X = this->pts.x;
    const auto F = f;
    Kokkos::parallel_for(
        "Isph::MlsCost::field", Kokkos::RangePolicy<Space>(0, total), KOKKOS_LAMBDA(int i) {
          double s = 1.0;
          for (int d = 0; d < Dim; ++d) s *= Kokkos::Experimental::sin(2.0 * M_PI * X(i, d));
          F(i) = s;
        });
  }
  /// Relative RMS errors of grad and of the Laplacian from the matrix rows (sum_k a_k f(index_k)).
  std::array<double, 2> errors() const {
    const auto X = this->pts.x;
    const auto g = grad;
    const auto F = f;
    const auto a = coeff;
    const auto nbr = this->nb;
    double s[4] = {};
    const double k = 2.0 * M_PI;
    Kokkos::parallel_reduce(
        "Isph::MlsCost::errors", Kokkos::RangePolicy<Space>(0, this->n),
        KOKKOS_LAMBDA(int i, double& eg, double& ng, double& el, double& nl) {
          for (int d = 0; d < Dim; ++d) {
            double gd = k;
            for (int e = 0; e < Dim; ++e) gd *= e == d ? Kokkos::Experimental::cos(k * X(i, e)) : Kokkos::Experimental::sin(k * X(i, e));
            eg += (g(i, d) - gd) * (g(i, d) - gd);
            ng += gd * gd;
          }
          double l = 0.0;
          for (size_t q = nbr.offset(i); q < nbr.offset(i + 1); ++q) l += a(q) * F(nbr.index(q));
          const double le = -Dim * k * k * F(i);
          el += (l - le) * (l - le);
          nl += le * le;
        },
        s[0], s[1], s[2], s[3]);
    return {std::sqrt(s[0] / s[1]), std::sqrt(s[2] / s[3])};
  }
};

struct Result {
  double setup, gradient, rows;
  std::array<double, 2> error;
};

template <int Dim> Result sph(Lattice<Dim>& L, int repeats) {
  Space space;
  TensorView<Dim, Mem> G("Isph::MlsCost::G", L.n), Lc("Isph::MlsCost::L", L.n);
  Result r{};
  r.setup = medianSeconds(repeats, [&] {
    computeVolumes(space, L.nb, L.w, L.V);
    copyToImages(space, L.pts.source, L.n, L.V);
    computeGradientCorrection(space, L.nb, L.w, ConstScalarView<Mem>(L.V), G);
    computeLaplacianCorrection(space, L.nb, L.w, ConstScalarView<Mem>(L.V), ConstTensorView<Dim, Mem>(G), Lc);
  });
  r.gradient = medianSeconds(
      repeats, [&] { correctedGradient(space, L.nb, L.w, ConstScalarView<Mem>(L.V), ConstTensorView<Dim, Mem>(G), ConstScalarView<Mem>(L.f), L.grad); });
  r.rows = medianSeconds(repeats, [&] {
    laplacianCoefficients(space, L.nb, L.w, ConstScalarView<Mem>(L.V), ConstTensorView<Dim, Mem>(G), ConstTensorView<Dim, Mem>(Lc), L.coeff);
  });
  r.error = L.errors();
  return r;
}

template <int Dim, int Order> Result mls(Lattice<Dim>& L, int repeats) {
  Space space;
  MlsOperators<Dim, Order, Mem> ops(L.n, L.w.radius());
  Result r{};
  r.setup = medianSeconds(repeats, [&] {
    if (computeMlsFit(space, L.nb, L.w, ops)) std::fprintf(stderr, "mls_cost: singular MLS fit\n");
  });
  r.gradient = medianSeconds(repeats, [&] { mlsGradient(space, L.nb, L.w, ops, ConstScalarView<Mem>(L.f), L.grad); });
  r.rows = medianSeconds(repeats, [&] { mlsLaplacianCoefficients(space, L.nb, L.w, ops, L.coeff); });
  r.error = L.errors();
  return r;
}

bool csv = false;

template <int Dim> void run(const std::vector<int>& sides, int repeats) {
  for (int side : sides) {
    Lattice<Dim> L(side);
    const double per = 1e9 / L.n;  // ns per particle
    auto print = [&](const char* op, const Result& r) {
      const double pairs = double(L.list.numPairs()) / L.n;
      if (csv)
        std::printf("%d,%s,%d,%d,%.1f,%.1f,%.1f,%.1f,%.4e,%.4e\n", Dim, op, side, L.n, pairs, r.setup * per, r.gradient * per, r.rows * per, r.error[0],
                    r.error[1]);
      else
        std::printf("%dD %-14s %4d^%d %8d  %5.1f pairs/p  setup %8.1f  grad %7.1f  rows %7.1f ns/p   grad err %.3e  lap err %.3e\n", Dim, op, side, Dim, L.n,
                    pairs, r.setup * per, r.gradient * per, r.rows * per, r.error[0], r.error[1]);
    };
    print("sph_corrected", sph(L, repeats));
    print("mls2", mls<Dim, 2>(L, repeats));
    print("mls3", mls<Dim, 3>(L, repeats));
    print("mls4", mls<Dim, 4>(L, repeats));
  }
}

std::vector<int> parseList(const char* s) {
  std::vector<int> v;
  for (const char* p = s; *p;) {
    v.push_back(std::atoi(p));
    while (*p && *p != ',') ++p;
    if (*p == ',') ++p;
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  std::vector<int> sides2{32, 64, 128, 256}, sides3{16, 24, 32, 48};
  int repeats = 5;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--tiny")) {
      sides2 = {12};
      sides3 = {8};
      repeats = 1;
    } else if (!std::strcmp(argv[a], "--csv")) {
      csv = true;
    } else if (!std::strcmp(argv[a], "--sides2") && a + 1 < argc) {
      sides2 = parseList(argv[++a]);
    } else if (!std::strcmp(argv[a], "--sides3") && a + 1 < argc) {
      sides3 = parseList(argv[++a]);
    } else if (!std::strcmp(argv[a], "--repeats") && a + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++a]));
    } else {
      std::fprintf(stderr, "usage: mls_cost [--sides2 N,N,...] [--sides3 N,N,...] [--repeats R] [--tiny] [--csv]\n");
      return 2;
    }
  }
  if (csv) std::printf("dim,operators,side,particles,pairs_per_particle,setup_ns,gradient_ns,laplacian_rows_ns,gradient_error,laplacian_error\n");
  run<2>(sides2, repeats);
  run<3>(sides3, repeats);
  return 0;
}
