// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Two fluids: every particle's density and dynamic viscosity (owned and ghosts, current
/// after a rebuild), and the reference density rho0 and kinematic viscosity nu0 the step's
/// settings hold (the first fluid's). A multiphase piece provides them (src/Multiphase.hpp).
#include "Config.hpp"

namespace Isph {

struct Materials {
  ConstScalarView<MemSpace> density, viscosity;
  double rho0 = 1.0, nu0 = 1.0;
};

}  // namespace Isph
