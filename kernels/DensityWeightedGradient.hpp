// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Two fluids (multiphase): rho0 (1/rho) grad f at row i as the pair sum
///   sum_j b_ij (f_j - f_i) G_i grad W_ij V_j,  b_ij = 2 rho0 / (rho_i + rho_j),
/// the pair means of the pressure rows (kernels/VariableCoefficientRows.hpp), so the correction
/// u -= dt/rho0 of it removes what the pressure system saw. (1/rho) grad p is what stays
/// continuous across the interface (hydrostatics: g); grad p itself jumps with rho.
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void densityWeightedGradient(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                             const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                             const ConstScalarView<typename ExecSpace::memory_space>& density, double rho0,
                             const ConstScalarView<typename ExecSpace::memory_space>& f, const PointView<Dim, typename ExecSpace::memory_space>& grad) {
  Kokkos::parallel_for(
      "Isph::DensityWeightedGradient", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim] = {};
        const double rho_i = density(i);
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double c = 2.0 * rho0 / (rho_i + density(j)) * (f(j) - f(i)) * w.derivativeOverR(rn) * volume(j);
          for (int d = 0; d < Dim; ++d) s[d] += c * r[d];
        });
        for (int m = 0; m < Dim; ++m) {
          double g = 0.0;
          for (int n = 0; n < Dim; ++n) g += G(i, m, n) * s[n];
          grad(i, m) = g;
        }
      });
}

}  // namespace Isph
