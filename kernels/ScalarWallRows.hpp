// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A scalar's walls in its rows (the electric double layer's potential): in a fluid row a
/// wall neighbour j holds the profile through i that meets j's condition at the wall, extended
/// linearly to j's depth (the mirror of WallMirror.hpp, d_i from j's tangent plane):
/// - Dirichlet f = w_j at the wall: f_j = alpha f_i + (1 - alpha) w_j, alpha = -d_j / d_i;
/// - Neumann df/dn = w_j (n into the fluid): f_j = f_i - w_j (d_i + d_j).
/// Its coefficient a_k moves to the diagonal (times alpha; 1 for Neumann) and a_k times the rest
/// to a known term, so that lap f_i = sum_k a_k f_k + known_i over fluid neighbours only. Wall
/// rows become empty.
#include "WallRows.hpp"

namespace Isph {

enum class ScalarWall { Dirichlet, Neumann };

template <class ExecSpace, int Dim>
void foldScalarWalls(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const WallMirror& mirror,
                     ScalarWall condition, const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                     const ConstScalarView<typename ExecSpace::memory_space>& depth, const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                     const ConstScalarView<typename ExecSpace::memory_space>& wall_value, const ScalarView<typename ExecSpace::memory_space>& rows,
                     const ScalarView<typename ExecSpace::memory_space>& known) {
  const bool dirichlet = condition == ScalarWall::Dirichlet;
  Kokkos::parallel_for(
      "Isph::FoldScalarWalls", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double b = 0.0;
        foldWallRow(i, nb, n_fluid, mirror, kind, depth, normal, rows, [&](double a, int j, double d_i) {
          if (!dirichlet) {
            b -= a * wall_value(j) * Math::max(d_i + depth(j), 0.0);
            return 1.0;
          }
          const double alpha = mirror.alpha(d_i, depth(j), -1.0);
          b += a * (1.0 - alpha) * wall_value(j);
          return alpha;
        });
        known(i) = b;
      });
}

}  // namespace Isph
