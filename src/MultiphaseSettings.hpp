// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The multiphase piece's settings (src/Multiphase.hpp), checked by the deck
/// (drivers/multiphase/MultiphaseDeck.hpp).
#include <kernels/PhaseProperties.hpp>

namespace Isph {

enum class SurfaceTensionModel { Csf };

struct MultiphaseSettings {
  FluidPair fluids;    ///< 0: the deck's fluid (fluid.*), 1: the second (multiphase.second.*)
  double sigma = 0.0;  ///< surface tension coefficient
  SurfaceTensionModel model = SurfaceTensionModel::Csf;
  double normal_threshold = 1e-4;  ///< |grad c~| h below this: no normal (and no curvature) there
  double spacing = 1.0;            ///< the particle spacing, for the capillary time-step limit
  double rho0() const { return fluids.density[0]; }
  double nu0() const { return fluids.viscosity[0] / fluids.density[0]; }
};

}  // namespace Isph
