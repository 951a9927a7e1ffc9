// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Trapezoidal advection of the fluid particles, x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2,
/// and how far they have gone since the last neighbour rebuild (what decides the next one).
#include "Types.hpp"

namespace Isph {

template <class ExecSpace, int Dim>
void advectTrapezoidal(const ExecSpace& space, int n_fluid, double half_dt, const ConstPointView<Dim, typename ExecSpace::memory_space>& x_old,
                       const MultiColumnView<typename ExecSpace::memory_space>& u_old, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                       const PointView<Dim, typename ExecSpace::memory_space>& x) {
  Kokkos::parallel_for(
      "Isph::Advection", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) x(i, d) = x_old(i, d) + half_dt * (u_old(i, d) + u(i, d));
      });
}

/// max_i |x_i - x_ref,i|^2 over rows 0 ... n - 1.
template <class ExecSpace, int Dim>
double maxSquaredDisplacement(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& x_ref) {
  double m = 0.0;
  Kokkos::parallel_reduce(
      "Isph::Advection::displacement", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        double s = 0.0;
        for (int d = 0; d < Dim; ++d) s += (x(i, d) - x_ref(i, d)) * (x(i, d) - x_ref(i, d));
        a = Kokkos::Experimental::fmax(a, s);
      },
      Kokkos::Max<double>(m));
  return m;
}

}  // namespace Isph
