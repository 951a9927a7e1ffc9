// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The pressure-increment equation's right-hand side and what is left of its constraint.
/// The projection asks for div u^{n+1} = (dt/2) tr(grad u^n grad u^n) on the midpoint geometry
/// (src/ProjectionSolver.hpp says why; half_dt = 0 for fixed particles), so
///   -L dp = -(rho/dt) (div u* - (dt/2) tr(grad u^n grad u^n))   on the fluid rows,
/// and 0 on wall rows (the Neumann extension); the initial guess is zero.
#include "Types.hpp"

namespace Isph {

/// tr(A A) = sum_ab A_ab A_ba of a velocity gradient gu(i, a, c) = d_a u_c.
template <int Dim, class Tensor> KOKKOS_INLINE_FUNCTION double traceOfSquare(const Tensor& gu, int i) {
  double tr = 0.0;
  for (int a = 0; a < Dim; ++a)
    for (int c = 0; c < Dim; ++c) tr += gu(i, a, c) * gu(i, c, a);
  return tr;
}

/// scale = -rho/dt; rows >= n_fluid get b = 0.
template <class ExecSpace, int Dim>
void poissonRhs(const ExecSpace& space, int n, int n_fluid, double scale, double half_dt, const ConstScalarView<typename ExecSpace::memory_space>& div,
                const ConstTensorView<Dim, typename ExecSpace::memory_space>& gu, const MultiColumnView<typename ExecSpace::memory_space>& b,
                const MultiColumnView<typename ExecSpace::memory_space>& dp) {
  Kokkos::parallel_for(
      "Isph::PoissonRhs", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        dp(i, 0) = 0.0;
        b(i, 0) = 0.0;
        if (i >= n_fluid) return;
        b(i, 0) = scale * (div(i) - half_dt * traceOfSquare<Dim>(gu, i));
      });
}

/// max over rows 0 ... n - 1 of |div u - (dt/2) tr(grad u grad u)| (the constraint's residual).
template <class ExecSpace, int Dim>
double constraintResidualMax(const ExecSpace& space, int n, double half_dt, const ConstScalarView<typename ExecSpace::memory_space>& div,
                             const ConstTensorView<Dim, typename ExecSpace::memory_space>& gu) {
  double m = 0.0;
  Kokkos::parallel_reduce(
      "Isph::PoissonRhs::residual", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) { a = Kokkos::Experimental::fmax(a, Kokkos::Experimental::fabs(div(i) - half_dt * traceOfSquare<Dim>(gu, i))); },
      Kokkos::Max<double>(m));
  return m;
}

}  // namespace Isph
