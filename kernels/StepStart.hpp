// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The state a time step starts from: saved (x^n, u^n, p^n) while the moving particles go
/// half a step to the midpoint x^n + dt/2 u^n, where the step's operators are built; and put
/// back after a failed step.
#include "Types.hpp"

namespace Isph {

/// Rows 0 ... n - 1 are saved; rows below `n_moving` also move to the midpoint.
template <class ExecSpace, int Dim>
void beginStep(const ExecSpace& space, int n, int n_moving, double half_dt, const PointView<Dim, typename ExecSpace::memory_space>& x,
               const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const ConstScalarView<typename ExecSpace::memory_space>& p,
               const PointView<Dim, typename ExecSpace::memory_space>& x_old, const MultiColumnView<typename ExecSpace::memory_space>& u_old,
               const ScalarView<typename ExecSpace::memory_space>& p_old) {
  Kokkos::parallel_for(
      "Isph::StepStart::midpoint", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) {
          x_old(i, d) = x(i, d);
          u_old(i, d) = u(i, d);
          if (i < n_moving) x(i, d) += half_dt * u(i, d);
        }
        p_old(i) = p(i);
      });
}

/// Rows 0 ... n - 1 get back what beginStep() saved.
template <class ExecSpace, int Dim>
void restoreStepStart(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& x_old,
                      const MultiColumnView<typename ExecSpace::memory_space>& u_old, const ConstScalarView<typename ExecSpace::memory_space>& p_old,
                      const PointView<Dim, typename ExecSpace::memory_space>& x, const PointView<Dim, typename ExecSpace::memory_space>& u,
                      const ScalarView<typename ExecSpace::memory_space>& p) {
  Kokkos::parallel_for(
      "Isph::StepStart::restore", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) {
          x(i, d) = x_old(i, d);
          u(i, d) = u_old(i, d);
        }
        p(i) = p_old(i);
      });
}

}  // namespace Isph
