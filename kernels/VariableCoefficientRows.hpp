// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Two fluids (multiphase): the Laplacian's rows a_k (kernels/CorrectedLaplacian.hpp) made
/// into the variable-coefficient operators of the step, pair by pair, on the same pattern:
///   pressure  rho0 div((1/rho) grad f)_i   = sum_j a_ij b_ij (f_j - f_i),  b_ij = 2 rho0 / (rho_i + rho_j)
///   velocity  div(mu grad u)_i / (rho_i nu0) = sum_j a_ij m_ij (u_j - u_i), m_ij = mu_ij / (rho_i nu0),
///             mu_ij = 2 mu_i mu_j / (mu_i + mu_j) (harmonic mean)
/// with each diagonal minus its row's sum, so constants stay in the null space. For smooth
/// coefficients, sum_j a_ij c_ij (f_j - f_i) = c_i lap f + grad c . grad f + O(h) because the rows
/// reproduce quadratics; at a jump the pair means are the usual SPH choice (Hu & Adams 2006).
/// The viscous term drops grad mu . (grad u)^T (zero away from the interface).
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim>
void variableCoefficientRows(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb,
                             const ConstScalarView<typename ExecSpace::memory_space>& density,
                             const ConstScalarView<typename ExecSpace::memory_space>& viscosity, double rho0, double nu0,
                             const ScalarView<typename ExecSpace::memory_space>& velocity_rows,
                             const ScalarView<typename ExecSpace::memory_space>& poisson_rows) {
  Kokkos::parallel_for(
      "Isph::VariableCoefficientRows", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        size_t diag = nb.offset(i);
        double sum_u = 0.0, sum_p = 0.0;
        const double rho_i = density(i), mu_i = viscosity(i), to_u = 1.0 / (rho_i * nu0);
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
          const int j = nb.index(k);
          if (j == i) {
            diag = k;
            continue;
          }
          const double a = velocity_rows(k), mu_j = viscosity(j);
          const double au = a * 2.0 * mu_i * mu_j / (mu_i + mu_j) * to_u;
          const double ap = a * 2.0 * rho0 / (rho_i + density(j));
          velocity_rows(k) = au;
          poisson_rows(k) = ap;
          sum_u += au;
          sum_p += ap;
        }
        velocity_rows(diag) = -sum_u;
        poisson_rows(diag) = -sum_p;
      });
}

}  // namespace Isph
