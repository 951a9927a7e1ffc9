// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Corrected velocity gradient grad u_i (gu(i, a, c) = d_a u_c) of the fluid rows, wall
/// neighbours seen through the wall mirror: u_j - u_i = gamma_ij (u_w,j - u_i), gamma = 1 - alpha
/// (the normal component's with the no-slip alpha at a slip wall: WallMirror). Its trace is the
/// divergence the projection constrains; mirroredGradientAndDivergence() also gives the
/// divergence of a second field from the same pass.
#include "PairLoop.hpp"
#include "MirroredWalls.hpp"

namespace Isph {

namespace Detail {
/// Sums s[n][c] = sum_j (u_j - u_i)_c W'/r r_n V_j for row i, a wall neighbour's difference seen
/// through the mirror (MirroredWalls), and t[n][c] the same for a second field v when Second.
template <bool Second, int Dim, class MemSpace, class Kernel>
KOKKOS_INLINE_FUNCTION void mirroredMoments(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const MirroredWalls<Dim, MemSpace>& walls,
                                            const ConstScalarView<MemSpace>& volume, const ConstPointView<Dim, MemSpace>& u,
                                            const ConstPointView<Dim, MemSpace>& v, int i, double (&s)[Dim][Dim], double (&t)[Dim][Dim]) {
  nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
    const double wv = w.derivativeOverR(rn) * volume(j);
    double du[Dim], dv[Dim];
    seenDifferences<Second>(walls, i, j, r, u, v, du, dv);
    for (int c = 0; c < Dim; ++c)
      for (int n = 0; n < Dim; ++n) {
        s[n][c] += du[c] * wv * r[n];
        if (Second) t[n][c] += dv[c] * wv * r[n];
      }
  });
}
}  // namespace Detail

template <class ExecSpace, int Dim, class Kernel>
void mirroredVelocityGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w, const WallMirror& mirror,
                              const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                              const ConstScalarView<typename ExecSpace::memory_space>& depth, const ConstScalarView<typename ExecSpace::memory_space>& slip,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                              const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const TensorView<Dim, typename ExecSpace::memory_space>& gu) {
  using Mem = typename ExecSpace::memory_space;
  const MirroredWalls<Dim, Mem> walls{mirror, kind, depth, slip, normal};
  Kokkos::parallel_for(
      "Isph::MirroredVelocityGradient", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim][Dim] = {}, unused[Dim][Dim];
        Detail::mirroredMoments<false, Dim, Mem>(nb, w, walls, volume, u, u, i, s, unused);
        for (int a = 0; a < Dim; ++a)
          for (int c = 0; c < Dim; ++c) {
            double g = 0.0;
            for (int n = 0; n < Dim; ++n) g += G(i, a, n) * s[n][c];
            gu(i, a, c) = g;
          }
      });
}

/// The velocity gradient of u (as above) and the divergence of v (its gradient's trace, the
/// same mirror) in one pass over the pairs: the projection needs both at once.
template <class ExecSpace, int Dim, class Kernel>
void mirroredGradientAndDivergence(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                                   const WallMirror& mirror, const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                                   const ConstScalarView<typename ExecSpace::memory_space>& depth,
                                   const ConstScalarView<typename ExecSpace::memory_space>& slip,
                                   const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                                   const ConstScalarView<typename ExecSpace::memory_space>& volume,
                                   const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                                   const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const TensorView<Dim, typename ExecSpace::memory_space>& gu,
                                   const ConstPointView<Dim, typename ExecSpace::memory_space>& v, const ScalarView<typename ExecSpace::memory_space>& div) {
  using Mem = typename ExecSpace::memory_space;
  const MirroredWalls<Dim, Mem> walls{mirror, kind, depth, slip, normal};
  Kokkos::parallel_for(
      "Isph::MirroredGradientAndDivergence", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim][Dim] = {}, t[Dim][Dim] = {};
        Detail::mirroredMoments<true, Dim, Mem>(nb, w, walls, volume, u, v, i, s, t);
        double d = 0.0;
        for (int a = 0; a < Dim; ++a) {
          double trace = 0.0;
          for (int c = 0; c < Dim; ++c) {
            double g = 0.0;
            for (int n = 0; n < Dim; ++n) g += G(i, a, n) * s[n][c];
            gu(i, a, c) = g;
          }
          for (int n = 0; n < Dim; ++n) trace += G(i, a, n) * t[n][a];
          d += trace;
        }
        div(i) = d;
      });
}

}  // namespace Isph
