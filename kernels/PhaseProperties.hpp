// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Two fluids (multiphase): each particle's density and dynamic viscosity from the
/// smoothed colour c~ (0: the first fluid, 1: the second; linear between), owned and ghost
/// particles alike.
#include "Types.hpp"

namespace Isph {

struct FluidPair {
  double density[2] = {1.0, 1.0};
  double viscosity[2] = {1.0, 1.0};  ///< dynamic: mu = rho nu
};

template <class ExecSpace>
void phaseProperties(const ExecSpace& space, int n, const FluidPair& fluids, const ConstScalarView<typename ExecSpace::memory_space>& colour,
                     const ScalarView<typename ExecSpace::memory_space>& density, const ScalarView<typename ExecSpace::memory_space>& viscosity) {
  Kokkos::parallel_for(
      "Isph::PhaseProperties", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const double c = colour(i);
        density(i) = (1.0 - c) * fluids.density[0] + c * fluids.density[1];
        viscosity(i) = (1.0 - c) * fluids.viscosity[0] + c * fluids.viscosity[1];
      });
}

}  // namespace Isph
