// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The applied field's force on the double layer's charge, in the velocity predictor's
/// right-hand side: rho_e = -eps lap psi = -eps kappa^2 psi_T g(psi) (Poisson-Boltzmann, psi in
/// thermal voltages psi_T), so the force per unit mass is
///   a_i = rho_e E / rho = -(eps kappa^2 psi_T / rho) g(psi_i) E,   rhs_i += dt a_i.
#include "PoissonBoltzmann.hpp"

namespace Isph {

/// `scale` = dt eps kappa^2 psi_T / rho.
template <class ExecSpace>
void addElectricForce(const ExecSpace& space, int n_fluid, int dim, double scale, const PbModel& m, const Kokkos::Array<double, 3>& E,
                      const ConstScalarView<typename ExecSpace::memory_space>& psi, const MultiColumnView<typename ExecSpace::memory_space>& rhs) {
  const int nd = dim < 3 ? dim : 3;  // E has three components (and GCC cannot see that dim <= 3)
  Kokkos::parallel_for(
      "Isph::AddElectricForce", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid), KOKKOS_LAMBDA(int i) {
        const double q = scale * m.g(psi(i));
        for (int d = 0; d < nd; ++d) rhs(i, d) -= q * E[d];
      });
}

}  // namespace Isph
