// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief What an open boundary's particles (layers one kernel support thick beyond an inflow or
/// outflow plane, src/Particles.hpp) hold, besides the inflow's prescribed velocity:
/// - extrapolateOutflow (velocity, homogeneous Neumann): after each correction an outflow
///   particle takes the kernel-weighted mean of its fluid neighbours' velocities (exact for a
///   developed flow to second order); the next step's fluid rows see it as a known value (the
///   mirror's alpha = 0, kernels/WallMirror.hpp). An implicit row for the same mean (the
///   particle an unknown of the Helmholtz system) measured the same: 5.69e-3 against 5.65e-3.
/// - outflowPressureRows (pressure, Dirichlet p = 0 at the plane): an outflow particle at depth d_i
///   beyond the plane takes the linear extension through the plane's zero of its fluid neighbours'
///   mean, p_i = -(d_i / dbar) pbar, with pbar their kernel-weighted mean and dbar their mean
///   distance from the plane; exact for a pressure linear in the distance (a constant value in the
///   layer would put a kink into Poiseuille's linear pressure). The row reads
///   -p_i - (d_i / dbar) sum_k s_k p_k = 0, s_k the weights summing to one; with no fluid particle
///   in reach (the layer's far side, which no fluid row sees), p_i = 0.
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void extrapolateOutflow(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const Kernel& w,
                        const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& volume,
                        const PointView<Dim, typename ExecSpace::memory_space>& u) {
  constexpr int outflow = 3;  // Kind::Outflow
  Kokkos::parallel_for(
      "Isph::ExtrapolateOutflow", Kokkos::RangePolicy<ExecSpace>(space, n_fluid, nb.n_rows), KOKKOS_LAMBDA(int i) {
        if (kind(i) != outflow) return;
        double sum = 0.0, m[Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
          if (kind(j) != 0) return;
          const double s = w.value(rn) * volume(j);
          sum += s;
          for (int d = 0; d < Dim; ++d) m[d] += s * u(j, d);
        });
        if (sum > 0.0)
          for (int d = 0; d < Dim; ++d) u(i, d) = m[d] / sum;
      });
}

template <class ExecSpace, int Dim, class Kernel>
void outflowPressureRows(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const Kernel& w,
                         const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                         const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstScalarView<typename ExecSpace::memory_space>& depth,
                         const ConstPointView<Dim, typename ExecSpace::memory_space>& normal, const ScalarView<typename ExecSpace::memory_space>& rows) {
  constexpr int outflow = 3;  // Kind::Outflow
  Kokkos::parallel_for(
      "Isph::OutflowPressureRows", Kokkos::RangePolicy<ExecSpace>(space, n_fluid, nb.n_rows), KOKKOS_LAMBDA(int i) {
        if (kind(i) != outflow) return;
        double sum = 0.0, dbar = 0.0;
        size_t diag = nb.offset(i);
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          if (kind(j) != 0) return;
          const double s = w.value(rn) * volume(j);
          double nr = 0.0;  // n_i . (x_j - x_i): r = x_i - x_j
          for (int a = 0; a < Dim; ++a) nr -= normal(i, a) * r[a];
          sum += s;
          dbar += s * (nr - depth(i));
        });
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
          rows(k) = 0.0;
          if (nb.index(k) == i) diag = k;
        }
        rows(diag) = -1.0;
        if (!(sum > 0.0 && dbar > 1e-3 * sum * depth(i))) return;  // no fluid in reach: p_i = 0
        const double c = depth(i) / (dbar / sum);
        nb.forPairs(i, [&](size_t k, int j, const double(&)[Dim], double rn) {
          if (kind(j) == 0) rows(k) = -c * w.value(rn) * volume(j) / sum;
        });
      });
}

}  // namespace Isph
