// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): the MLS fit's small dense solves in registers (kernels/MlsFit.hpp:
// moments and Cholesky per particle in one kernel) against KokkosBatched (perf/MlsFitBatched.hpp:
// moments into a View, SerialLU + SerialSolveLU, Unblocked and Blocked; and the same split with
// the register Cholesky in the second kernel), on a 0.25 dx perturbed
// periodic lattice with h = 1.5 dx, orders 2-4 in 2D and 3D. Prints ns per particle of each fit,
// the factor's share of it, the bytes per particle the batched moments need, and the largest
// difference between the two fits' weights relative to the largest weight.
//   mls_solve [--side2 N] [--side3 N] [--repeats R] [--tiny]
#include "MlsFitBatched.hpp"
#include "PeriodicPoints.hpp"
#include "Timing.hpp"
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace Isph;
using Space = Kokkos::DefaultExecutionSpace;
using Mem = Space::memory_space;

namespace {

template <int Dim> using Points = IsphPerf::PeriodicPoints<Dim>;

/// max |a - b| / max |a| over the weights z of two fits.
template <class Z> double relativeDifference(const Z& a, const Z& b) {
  double d = 0.0, m = 0.0;
  Kokkos::parallel_reduce(
      "Isph::MlsSolve::difference", Kokkos::RangePolicy<Space>(0, static_cast<int>(a.extent(0))),
      KOKKOS_LAMBDA(int i, double& dd, double& mm) {
        for (size_t o = 0; o < a.extent(1); ++o)
          for (size_t q = 0; q < a.extent(2); ++q) {
            const double e = Kokkos::Experimental::fabs(a(i, o, q) - b(i, o, q)), v = Kokkos::Experimental::fabs(a(i, o, q));
            dd = e > dd ? e : dd;
            mm = v > mm ? v : mm;
          }
      },
      Kokkos::Max<double>(d), Kokkos::Max<double>(m));
  return m > 0.0 ? d / m : d;
}

template <int Dim, int Order> void compare(Points<Dim>& P, int repeats) {
  using namespace KokkosBatched;
  Space space;
  MlsOperators<Dim, Order, Mem> reg(P.n, P.w.radius()), unb(P.n, P.w.radius()), blk(P.n, P.w.radius()), spl(P.n, P.w.radius());
  IsphPerf::BatchedMlsStorage<Dim, Order, Mem> store(P.n);
  int bad = 0;
  const double t_reg = IsphPerf::timeIt(repeats, [&] { bad += computeMlsFit(space, P.nb, P.w, reg) ? 1 : 0; }).median;
  const double t_unb = IsphPerf::timeIt(repeats, [&] {
                         bad += IsphPerf::computeMlsFitInTwoKernels<IsphPerf::BatchedLU<Algo::LU::Unblocked>>(space, P.nb, P.w, unb, store);
                       }).median;
  const double t_blk = IsphPerf::timeIt(repeats, [&] {
                         bad += IsphPerf::computeMlsFitInTwoKernels<IsphPerf::BatchedLU<Algo::LU::Blocked>>(space, P.nb, P.w, blk, store);
                       }).median;
  const double t_spl =
      IsphPerf::timeIt(repeats, [&] { bad += IsphPerf::computeMlsFitInTwoKernels<IsphPerf::RegisterCholesky>(space, P.nb, P.w, spl, store); }).median;
  // the moments alone (the part every variant has), into the batched storage
  const double t_mom = IsphPerf::timeIt(repeats, [&] { IsphPerf::momentsIntoView(space, P.nb, P.w, reg, store.M, false); }).median;
  constexpr int Q = MlsOperators<Dim, Order, Mem>::Q;
  const double per = 1e9 / P.n;
  std::printf(
      "%dD m=%d Q=%2d %7d particles %5.1f pairs/p | registers %8.1f | batched unblocked %8.1f  blocked %8.1f | split, register Cholesky %8.1f ns/p | moments alone %8.1f | "
      "batched storage %6.0f B/p | weights differ by %.1e (unblocked) %.1e (blocked) %.1e (split)%s\n",
      Dim, Order, Q, P.n, double(P.list.numPairs()) / P.n, t_reg * per, t_unb * per, t_blk * per, t_spl * per, t_mom * per, 8.0 * Q * (Q + Dim + 1),
      relativeDifference(reg.z, unb.z), relativeDifference(reg.z, blk.z), relativeDifference(reg.z, spl.z), bad ? "  (a fit failed)" : "");
}

template <int Dim> void run(int side, int repeats) {
  Points<Dim> P(side);
  compare<Dim, 2>(P, repeats);
  compare<Dim, 3>(P, repeats);
  compare<Dim, 4>(P, repeats);
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  int side2 = 256, side3 = 40, repeats = 5;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--tiny")) {
      side2 = 12;
      side3 = 8;
      repeats = 1;
    } else if (!std::strcmp(argv[a], "--side2") && a + 1 < argc) {
      side2 = std::atoi(argv[++a]);
    } else if (!std::strcmp(argv[a], "--side3") && a + 1 < argc) {
      side3 = std::atoi(argv[++a]);
    } else if (!std::strcmp(argv[a], "--repeats") && a + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++a]));
    } else {
      std::fprintf(stderr, "usage: mls_solve [--side2 N] [--side3 N] [--repeats R] [--tiny]\n");
      return 2;
    }
  }
  run<2>(side2, repeats);
  run<3>(side3, repeats);
  return 0;
}
