// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Corrected velocity gradient grad u_i (gu(i, a, c) = d_a u_c) of the fluid rows, wall
/// neighbours seen through the wall mirror: u_j - u_i = gamma_ij (u_w,j - u_i). Its trace is the
/// divergence the projection constrains.
#include "PairLoop.hpp"
#include "WallMirror.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void mirroredVelocityGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w, const WallMirror& mirror,
                              const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                              const ConstScalarView<typename ExecSpace::memory_space>& depth, const ConstScalarView<typename ExecSpace::memory_space>& slip,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                              const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const TensorView<Dim, typename ExecSpace::memory_space>& gu) {
  Kokkos::parallel_for(
      "Isph::MirroredVelocityGradient", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim][Dim] = {};  // s[n][c] = sum_j (u_j - u_i)_c dW/dr r_n / r V_j
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double wv = w.derivative(rn) / rn * volume(j);
          double gamma = 1.0;
          if (kind(j) != 0) {
            double nr = 0.0;
            for (int a = 0; a < Dim; ++a) nr += normal(j, a) * r[a];
            gamma = 1.0 - mirror.alpha(mirror.distance(depth(i), nr, depth(j)), depth(j), slip(j));
          }
          for (int c = 0; c < Dim; ++c) {
            const double du = gamma * (u(j, c) - u(i, c));  // fluid j: gamma = 1
            for (int n = 0; n < Dim; ++n) s[n][c] += du * wv * r[n];
          }
        });
        for (int a = 0; a < Dim; ++a)
          for (int c = 0; c < Dim; ++c) {
            double g = 0.0;
            for (int n = 0; n < Dim; ++n) g += G(i, a, n) * s[n][c];
            gu(i, a, c) = g;
          }
      });
}

}  // namespace Isph
