// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief What an open boundary's particles (layers one kernel support thick beyond an inflow or
/// outflow plane, src/Particles.hpp) hold, besides the inflow's prescribed velocity:
/// - extrapolateOutflow (velocity, homogeneous Neumann): after each correction an outflow
///   particle takes the value on the plane in front of it of the quadratic fitted along the
///   plane to its fluid neighbours' velocities (kernels/FluidFit.hpp: the fit in the tangential
///   coordinates, constant across the plane), exact for a developed flow; deeper bands also fit
///   to the bands before them. The next step's fluid rows see it as a known value (the mirror's
///   alpha = 0, kernels/WallMirror.hpp). The kernel-weighted mean it replaces is off by O(dx^2)
///   (one-sided at the walls: 0.254 against 0.162 next to a plate at 20 across), which the
///   projection turned into a flux deficit and a pressure kink at the outflow.
/// - extrapolateInflowPressure (after each correction): an inflow particle's pressure is the
///   linear fit to its fluid neighbours' and the shallower bands', at the particle: the
///   pressure's gradient continues into the layer (a Shepard mean froze it flat, and the fluid
///   rows next to the inflow saw half the pressure gradient). The pressure increment stays
///   Neumann there (Shepard rows, as at walls).
/// - outflowPressureRows (pressure, Dirichlet p = 0 at the plane): an outflow particle at depth d_i
///   beyond the plane takes the linear extension through the plane's zero of its fluid neighbours'
///   mean, p_i = -(d_i / dbar) pbar, with pbar their kernel-weighted mean and dbar their mean
///   distance from the plane; exact for a pressure linear in the distance (a constant value in the
///   layer would put a kink into Poiseuille's linear pressure). The row reads
///   -p_i - (d_i / dbar) sum_k s_k p_k = 0, s_k the weights summing to one; with no fluid particle
///   in reach (the layer's far side, which no fluid row sees), p_i = 0.
#include "FluidFit.hpp"
#include "PairLoop.hpp"

namespace Isph {

/// The extrapolations go layer by layer: bands of a quarter support in depth, shallowest first,
/// enough of them to cover the layer of one support.
constexpr int open_bands = 5;
template <class Kernel> double openBand(const Kernel& w) {
  return 0.25 * w.radius();
}

template <class ExecSpace, int Dim, class Kernel>
void extrapolateOutflow(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const Kernel& w,
                        const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& depth,
                        const ConstPointView<Dim, typename ExecSpace::memory_space>& normal, double above, double below,
                        const PointView<Dim, typename ExecSpace::memory_space>& u) {
  constexpr int outflow = 3;  // Kind::Outflow
  const double inv_eps = 1.0 / w.radius();
  Kokkos::parallel_for(
      "Isph::ExtrapolateOutflow", Kokkos::RangePolicy<ExecSpace>(space, n_fluid, nb.n_rows), KOKKOS_LAMBDA(int i) {
        if (kind(i) != outflow || depth(i) < above || depth(i) >= below) return;
        auto fluid = [&](int j) { return kind(j) == 0 || (kind(j) == outflow && depth(j) < above); };
        double n[Dim], t[2][Dim] = {};
        for (int d = 0; d < Dim; ++d) n[d] = normal(i, d);
        planeTangents<Dim>(n, t);
        auto along = [&](const double(&r)[Dim], double(&y)[3]) {  // x_j - x_i along the plane
          for (int a = 0; a < Dim - 1; ++a) {
            y[a] = 0.0;
            for (int d = 0; d < Dim; ++d) y[a] -= r[d] * t[a][d] * inv_eps;
          }
        };
        double m[Dim] = {};
        auto add = [&](int j, double s) {
          for (int d = 0; d < Dim; ++d) m[d] += s * u(j, d);
        };
        if (fitAt<FitBasis<Dim - 1, 2>>(nb, w, i, fluid, along, add) || fitAt<FitBasis<Dim - 1, 1>>(nb, w, i, fluid, along, add) ||
            fitAt<FitBasis<Dim - 1, 0>>(nb, w, i, fluid, along, add))
          for (int d = 0; d < Dim; ++d) u(i, d) = m[d];
      });
}

/// The inflow particles' pressure: the linear fit to the pressure of their fluid neighbours and of
/// the inflow particles less deep than `below`, at the particle; one call per band of depths
/// [above, below), shallowest first (the deeper layers' fluid neighbours alone lie on a line).
/// Where the fit is undetermined, the mean of those neighbours.
template <class ExecSpace, int Dim, class Kernel>
void extrapolateInflowPressure(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const Kernel& w,
                               const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                               const ConstScalarView<typename ExecSpace::memory_space>& depth, double above, double below,
                               const ScalarView<typename ExecSpace::memory_space>& p) {
  constexpr int inflow = 2;  // Kind::Inflow
  const double inv_eps = 1.0 / w.radius();
  Kokkos::parallel_for(
      "Isph::ExtrapolateInflowPressure", Kokkos::RangePolicy<ExecSpace>(space, n_fluid, nb.n_rows), KOKKOS_LAMBDA(int i) {
        if (kind(i) != inflow || depth(i) < above || depth(i) >= below) return;
        auto known = [&](int j) { return kind(j) == 0 || (kind(j) == inflow && depth(j) < above); };
        auto scaled = [&](const double(&r)[Dim], double(&y)[3]) {
          for (int d = 0; d < Dim; ++d) y[d] = -r[d] * inv_eps;
        };
        double m = 0.0;
        auto add = [&](int j, double s) { m += s * p(j); };
        if (fitAt<FitBasis<Dim, 1>>(nb, w, i, known, scaled, add) || fitAt<FitBasis<Dim, 0>>(nb, w, i, known, scaled, add)) p(i) = m;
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
