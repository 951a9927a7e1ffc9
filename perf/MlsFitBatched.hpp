// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The MLS fit of kernels/MlsFit.hpp with its small dense solves done by KokkosBatched
/// (Kokkos Kernels, in Trilinos) instead of in registers: the moments M_i go into a View
/// (n x Q x Q), SerialLU factors each (no pivoting: M_i is symmetric positive definite) and
/// SerialSolveLU solves for the Dim + 1 outputs at once. The alternative perf/mls_solve.cpp
/// measures against the register Cholesky; the step does not use it.
#include <kernels/MlsFit.hpp>
#include <KokkosBatched_LU_Decl.hpp>
#include <KokkosBatched_LU_Serial_Impl.hpp>
#include <KokkosBatched_SolveLU_Decl.hpp>

namespace IsphPerf {

template <int Dim, int Order, class MemSpace> struct BatchedMlsStorage {
  static constexpr int Q = Isph::MlsBasis<Dim, Order>::size;
  Kokkos::View<double***, Kokkos::LayoutRight, MemSpace> M;  ///< n x Q x Q moments, then their LU factors
  Kokkos::View<double***, Kokkos::LayoutRight, MemSpace> B;  ///< n x Q x (Dim + 1): right-hand sides, then z
  explicit BatchedMlsStorage(int n) : M("Isph::MlsBatched::M", n, Q, Q), B("Isph::MlsBatched::B", n, Q, Dim + 1) {}
};

namespace Detail {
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
}  // namespace Detail

/// Fits every row into ops.z as computeMlsFit does, with ArgAlgo (KokkosBatched::Algo::LU::
/// Unblocked or Blocked) for the factor and the solves. Returns the rows whose factor failed.
template <class ArgAlgo, class ExecSpace, int Dim, int Order, class Kernel>
int computeMlsFitBatched(const ExecSpace& space, const Isph::Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                         const Isph::MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops,
                         const BatchedMlsStorage<Dim, Order, typename ExecSpace::memory_space>& store) {
  using Mem = typename ExecSpace::memory_space;
  using Ops = Isph::MlsOperators<Dim, Order, Mem>;
  using Basis = typename Ops::Basis;
  constexpr int Q = Ops::Q;
  const auto M = store.M;
  const auto B = store.B;
  const auto z = ops.z;
  const double inv_eps = ops.inv_eps;
  Detail::momentsIntoView(space, nb, w, ops, M, true);
  int failed = 0;
  Kokkos::parallel_reduce(
      "Isph::MlsBatched::factorSolve", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows),
      KOKKOS_LAMBDA(int i, int& bad) {
        const auto Mi = Kokkos::subview(M, i, Kokkos::ALL(), Kokkos::ALL());
        const auto Bi = Kokkos::subview(B, i, Kokkos::ALL(), Kokkos::ALL());
        for (int q = 0; q < Q; ++q)
          for (int o = 0; o <= Dim; ++o) Bi(q, o) = 0.0;
        for (int d = 0; d < Dim; ++d) Bi(Basis::linear(d), d) = inv_eps;
        if (Order >= 2)
          for (int d = 0; d < Dim; ++d) Bi(Basis::square(d), Dim) = 2.0 * inv_eps * inv_eps;
        const int r =
            KokkosBatched::SerialLU<ArgAlgo>::invoke(Mi, 1e-300) + KokkosBatched::SerialSolveLU<KokkosBatched::Trans::NoTranspose, ArgAlgo>::invoke(Mi, Bi);
        for (int o = 0; o <= Dim; ++o)
          for (int q = 0; q < Q; ++q) z(i, o, q) = Bi(q, o);
        bad += r != 0 ? 1 : 0;
      },
      failed);
  return failed;
}

/// The same two kernels with the register Cholesky of kernels/SmallDense.hpp in the second:
/// tells the split (moments through memory) apart from the factorisation.
template <class ExecSpace, int Dim, int Order, class Kernel>
int computeMlsFitSplit(const ExecSpace& space, const Isph::Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                       const Isph::MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops,
                       const BatchedMlsStorage<Dim, Order, typename ExecSpace::memory_space>& store) {
  using Mem = typename ExecSpace::memory_space;
  using Ops = Isph::MlsOperators<Dim, Order, Mem>;
  using Basis = typename Ops::Basis;
  constexpr int Q = Ops::Q;
  const auto M = store.M;
  const auto z = ops.z;
  const double inv_eps = ops.inv_eps;
  Detail::momentsIntoView(space, nb, w, ops, M, false);
  int failed = 0;
  Kokkos::parallel_reduce(
      "Isph::MlsBatched::choleskySolve", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows),
      KOKKOS_LAMBDA(int i, int& bad) {
        double m[Q][Q];
        for (int a = 0; a < Q; ++a)
          for (int b = 0; b <= a; ++b) m[a][b] = M(i, a, b);
        const bool ok = Isph::choleskyFactor<Q>(m, 1e-12);
        for (int o = 0; o <= Dim; ++o) {
          double t[Q] = {};
          if (o < Dim)
            t[Basis::linear(o)] = inv_eps;
          else if (Order >= 2)
            for (int d = 0; d < Dim; ++d) t[Basis::square(d)] = 2.0 * inv_eps * inv_eps;
          if (ok) Isph::choleskySolve<Q>(m, t);
          for (int q = 0; q < Q; ++q) z(i, o, q) = ok ? t[q] : 0.0;
        }
        bad += ok ? 0 : 1;
      },
      failed);
  return failed;
}

}  // namespace IsphPerf
