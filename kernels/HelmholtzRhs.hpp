// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Right-hand side of the theta-scheme velocity predictor
///   (I - theta c L) u* = (I + (1 - theta) c L) u^n - dt/rho grad p^n + dt g + c b,   c = dt nu,
/// with (I + (1 - theta) c L) u^n = u^n + r (u^n - A_H u^n), r = (1 - theta)/theta, from one
/// product A_H u^n with the assembled matrix; b is the walls' known part of L u (zero without
/// walls). Wall rows (i >= n_fluid) are the identity: u = u_w. Also the explicit form
/// (theta = 0), one component at a time, for comparison.
#include "Types.hpp"

namespace Isph {

/// Physical constants of the predictor's right-hand side.
struct HelmholtzRhsTerms {
  double r = 0.0;       ///< (1 - theta) / theta (0: backward Euler, no A_H u^n needed)
  double dt_rho = 0.0;  ///< dt / rho
  double dt = 0.0;
  double c = 0.0;                               ///< dt nu
  bool walls = false;                           ///< add c b (the walls' known part)
  Kokkos::Array<double, 3> g{{0.0, 0.0, 0.0}};  ///< body force (acceleration)
};

template <class ExecSpace, int Dim>
void helmholtzRhs(const ExecSpace& space, int n, int n_fluid, const HelmholtzRhsTerms& t, const MultiColumnView<typename ExecSpace::memory_space>& un,
                  const MultiColumnView<typename ExecSpace::memory_space>& au, const ConstPointView<Dim, typename ExecSpace::memory_space>& grad_p,
                  const ConstPointView<Dim, typename ExecSpace::memory_space>& known, const MultiColumnView<typename ExecSpace::memory_space>& rhs) {
  const double r = t.r, dt_rho = t.dt_rho, dt = t.dt, c = t.c;
  const bool walls = t.walls;
  const auto g = t.g;
  Kokkos::parallel_for(
      "Isph::HelmholtzRhs", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d)
          rhs(i, d) = i >= n_fluid
                          ? un(i, d)
                          : un(i, d) + (r > 0.0 ? r * (un(i, d) - au(i, d)) : 0.0) - dt_rho * grad_p(i, d) + dt * g[d] + (walls ? c * known(i, d) : 0.0);
      });
}

/// Explicit viscous term, component k: u*_k = u^n_k + dt nu (L u^n)_k - dt/rho d_k p^n.
template <class ExecSpace, int Dim>
void explicitViscousUpdate(const ExecSpace& space, int n, int k, double c, double dt_rho, const MultiColumnView<typename ExecSpace::memory_space>& un,
                           const ConstScalarView<typename ExecSpace::memory_space>& lap_k, const ConstPointView<Dim, typename ExecSpace::memory_space>& grad_p,
                           const MultiColumnView<typename ExecSpace::memory_space>& us) {
  Kokkos::parallel_for(
      "Isph::HelmholtzRhs::explicit", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i) { us(i, k) = un(i, k) + c * lap_k(i) - dt_rho * grad_p(i, k); });
}

}  // namespace Isph
