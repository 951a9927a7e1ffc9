// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief MLS velocity gradient gu(i, a, c) = d_a u_c = sum_j c_ij^a (u_j - u_i)_c, and the same
/// pass with the divergence of a second field v (the step's tr(grad u grad u) and div u* in one
/// walk over the pairs), c_ij^a the fit's derivative weights (MlsFit.hpp). With walls, a wall
/// neighbour's difference is the mirror's (MirroredWalls.hpp), as in the corrected SPH gradient.
#include "MirroredWalls.hpp"
#include "MlsFit.hpp"

namespace Isph {

namespace Detail {
/// gu_i of u and, if Second, div v_i; Walls: NoWalls or MirroredWalls.
template <bool Second, int Dim, int Order, class MemSpace, class Kernel, class Walls>
KOKKOS_INLINE_FUNCTION void mlsVelocityGradientAt(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const MlsOperators<Dim, Order, MemSpace>& ops,
                                                  const Walls& walls, const ConstPointView<Dim, MemSpace>& u, const ConstPointView<Dim, MemSpace>& v, int i,
                                                  double (&g)[Dim][Dim], double& div) {
  constexpr int Q = MlsOperators<Dim, Order, MemSpace>::Q;
  for (int a = 0; a < Dim; ++a)
    for (int c = 0; c < Dim; ++c) g[a][c] = 0.0;
  div = 0.0;
  nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
    double p[Q];
    const double wij = ops.basisAt(w, r, rn, p);
    double du[Dim], dv[Dim];
    seenDifferences<Second>(walls, i, j, r, u, v, du, dv);
    for (int a = 0; a < Dim; ++a) {
      const double ca = ops.weight(i, a, wij, p);
      for (int c = 0; c < Dim; ++c) g[a][c] += ca * du[c];
      if (Second) div += ca * dv[a];
    }
  });
}
}  // namespace Detail

namespace Detail {
/// The launch both entry points share: gu everywhere, div v too if Second.
template <bool Second, class ExecSpace, int Dim, int Order, class Kernel, class Walls>
void mlsVelocityGradientLaunch(const char* label, const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                               const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops, const Walls& walls,
                               const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const TensorView<Dim, typename ExecSpace::memory_space>& gu,
                               const ConstPointView<Dim, typename ExecSpace::memory_space>& v, const ScalarView<typename ExecSpace::memory_space>& div) {
  using Mem = typename ExecSpace::memory_space;
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double g[Dim][Dim], d;
        mlsVelocityGradientAt<Second, Dim, Order, Mem>(nb, w, ops, walls, u, v, i, g, d);
        for (int a = 0; a < Dim; ++a)
          for (int c = 0; c < Dim; ++c) gu(i, a, c) = g[a][c];
        if constexpr (Second) div(i) = d;
      });
}
}  // namespace Detail

/// walls: NoWalls (periodic) or the MirroredWalls of the run.
template <class ExecSpace, int Dim, int Order, class Kernel, class Walls = NoWalls>
void mlsVelocityGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                         const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                         const TensorView<Dim, typename ExecSpace::memory_space>& gu, const Walls& walls = {}) {
  Detail::mlsVelocityGradientLaunch<false>("Isph::MlsVelocityGradient", space, nb, w, ops, walls, u, gu, u, ScalarView<typename ExecSpace::memory_space>());
}

template <class ExecSpace, int Dim, int Order, class Kernel, class Walls = NoWalls>
void mlsGradientAndDivergence(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                              const MlsOperators<Dim, Order, typename ExecSpace::memory_space>& ops,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const TensorView<Dim, typename ExecSpace::memory_space>& gu,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& v, const ScalarView<typename ExecSpace::memory_space>& div,
                              const Walls& walls = {}) {
  Detail::mlsVelocityGradientLaunch<true>("Isph::MlsGradientAndDivergence", space, nb, w, ops, walls, u, gu, v, div);
}

}  // namespace Isph
