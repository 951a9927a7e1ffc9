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
#include "PairLoop.hpp"
#include "WallMirror.hpp"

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
        if (i >= n_fluid) {
          for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) rows(k) = 0.0;
        } else {
          size_t diag = nb.offset(i);
          double to_diag = 0.0;
          for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
            const int j = nb.index(k);
            if (j == i) diag = k;
            if (kind(j) == 0) continue;
            double nr = 0.0;  // n_j . (x_i - x_j)
            for (int a = 0; a < Dim; ++a) nr += normal(j, a) * (nb.x(i, a) - nb.x(j, a));
            const double d_i = mirror.distance(depth(i), nr, depth(j));
            if (dirichlet) {
              const double alpha = mirror.alpha(d_i, depth(j), -1.0);
              to_diag += rows(k) * alpha;
              b += rows(k) * (1.0 - alpha) * wall_value(j);
            } else {
              to_diag += rows(k);
              b -= rows(k) * wall_value(j) * Math::max(d_i + depth(j), 0.0);
            }
            rows(k) = 0.0;
          }
          rows(diag) += to_diag;
        }
        known(i) = b;
      });
}

}  // namespace Isph
