// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The MLS fit of kernels/MlsFit.hpp in two kernels, with its small dense solves done by
/// KokkosBatched (Kokkos Kernels, in Trilinos) instead of in registers: the moments M_i go into a
/// View (n x Q x Q), then SerialLU factors each (no pivoting: M_i is symmetric positive definite)
/// and SerialSolveLU solves for the Dim + 1 outputs at once. The same two kernels with the
/// register Cholesky in the second tell the split (moments through memory) apart from the
/// factorisation. The alternatives perf/mls_solve.cpp measures against the fused register fit;
/// the step does not use them.
#include <kernels/MlsFit.hpp>
#include <KokkosBatched_LU_Decl.hpp>
#include <KokkosBatched_LU_Serial_Impl.hpp>
#include <KokkosBatched_SolveLU_Decl.hpp>

namespace IsphPerf {

template <int Dim, int Order, class MemSpace> struct BatchedMlsStorage {
  static constexpr int Q = Isph::MlsBasis<Dim, Order>::size;
  Kokkos::View<double***, Kokkos::LayoutRight, MemSpace> M;  ///< n x Q x Q moments, then their factors
  Kokkos::View<double***, Kokkos::LayoutRight, MemSpace> B;  ///< n x Q x (Dim + 1): right-hand sides, then z
  explicit BatchedMlsStorage(int n) : M("Isph::MlsBatched::M", n, Q, Q), B("Isph::MlsBatched::B", n, Q, Dim + 1) {}
};

/// Row i's solve by KokkosBatched (ArgAlgo: KokkosBatched::Algo::LU::Unblocked or Blocked), on
/// the full moments.
template <class ArgAlgo> struct BatchedLU {
  static constexpr bool full = true;
  template <class Ops, class Storage> KOKKOS_INLINE_FUNCTION static bool solve(const Ops& ops, const Storage& store, int i) {
    const auto Mi = Kokkos::subview(store.M, i, Kokkos::ALL(), Kokkos::ALL());
    const auto Bi = Kokkos::subview(store.B, i, Kokkos::ALL(), Kokkos::ALL());
    for (int o = 0; o < Ops::outputs; ++o) {
      double t[Ops::Q];
      ops.target(o, t);
      for (int q = 0; q < Ops::Q; ++q) Bi(q, o) = t[q];
    }
    const int r =
        KokkosBatched::SerialLU<ArgAlgo>::invoke(Mi, 1e-300) + KokkosBatched::SerialSolveLU<KokkosBatched::Trans::NoTranspose, ArgAlgo>::invoke(Mi, Bi);
    for (int o = 0; o < Ops::outputs; ++o)
      for (int q = 0; q < Ops::Q; ++q) ops.z(i, o, q) = Bi(q, o);
    return r == 0;
  }
};

/// Row i's solve by the register Cholesky of kernels/SmallDense.hpp, on the lower triangle.
struct RegisterCholesky {
  static constexpr bool full = false;
  template <class Ops, class Storage> KOKKOS_INLINE_FUNCTION static bool solve(const Ops& ops, const Storage& store, int i) {
    double m[Ops::Q][Ops::Q];
    for (int a = 0; a < Ops::Q; ++a)
      for (int b = 0; b <= a; ++b) m[a][b] = store.M(i, a, b);
    const bool ok = Isph::choleskyFactor<Ops::Q>(m, 1e-12);
    for (int o = 0; o < Ops::outputs; ++o) {
      double t[Ops::Q];
      ops.target(o, t);
      if (ok) Isph::choleskySolve<Ops::Q>(m, t);
      for (int q = 0; q < Ops::Q; ++q) ops.z(i, o, q) = ok ? t[q] : 0.0;
    }
    return ok;
  }
};

/// M(i) = the moments of row i (both triangles when `full`, else the lower one).
template <class ExecSpace, int Dim, int Order, class Kernel>
void momentsIntoView(const ExecSpace& space, const Isph::Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                     const Isph::MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops,
                     const Kokkos::View<double***, Kokkos::LayoutRight, typename ExecSpace::memory_space>& M, bool full) {
  using Mem = typename ExecSpace::memory_space;
  constexpr int Q = Isph::MlsOperators<Dim, Order, Mem>::Q;
  Kokkos::parallel_for(
      "Isph::MlsBatched::moments", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double m[Q][Q];
        Isph::Detail::mlsMoments<Dim, Order, Mem>(nb, w, ops, i, m);
        for (int a = 0; a < Q; ++a)
          for (int b = 0; b <= a; ++b) {
            M(i, a, b) = m[a][b];
            if (full) M(i, b, a) = m[a][b];
          }
      });
}

/// Fits every row into ops.z as computeMlsFit does, in two kernels (moments, then Solver's
/// per-row solve). Returns the rows whose factor failed.
template <class Solver, class ExecSpace, int Dim, int Order, class Kernel>
int computeMlsFitInTwoKernels(const ExecSpace& space, const Isph::Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                              const Isph::MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops,
                              const BatchedMlsStorage<Dim, Order, typename ExecSpace::memory_space>& store) {
  momentsIntoView(space, nb, w, ops, store.M, Solver::full);
  int failed = 0;
  Kokkos::parallel_reduce(
      "Isph::MlsBatched::solve", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows),
      KOKKOS_LAMBDA(int i, int& bad) { bad += Solver::solve(ops, store, i) ? 0 : 1; }, failed);
  return failed;
}

}  // namespace IsphPerf
