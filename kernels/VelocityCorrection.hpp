// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The projection's correction: p^{n+1} = p^n + dp (dp also copied where its gradient is
/// taken, a View with room for ghosts), then u^{n+1} = u* - dt/rho grad dp on the fluid rows.
#include "Types.hpp"

namespace Isph {

template <class ExecSpace>
void addPressureIncrement(const ExecSpace& space, int n, const MultiColumnView<typename ExecSpace::memory_space>& dp_cols,
                          const ScalarView<typename ExecSpace::memory_space>& dp, const ScalarView<typename ExecSpace::memory_space>& p) {
  Kokkos::parallel_for(
      "Isph::VelocityCorrection::pressure", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        dp(i) = dp_cols(i, 0);
        p(i) += dp_cols(i, 0);
      });
}

template <class ExecSpace, int Dim>
void correctVelocity(const ExecSpace& space, int n_fluid, double dt_rho, const MultiColumnView<typename ExecSpace::memory_space>& ustar,
                     const ConstPointView<Dim, typename ExecSpace::memory_space>& grad_dp, const PointView<Dim, typename ExecSpace::memory_space>& u) {
  Kokkos::parallel_for(
      "Isph::VelocityCorrection", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) u(i, d) = ustar(i, d) - dt_rho * grad_dp(i, d);
      });
}

}  // namespace Isph
