// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The passive species piece's settings (src/PassiveSpecies.hpp), checked by the deck.
#include <Teuchos_ParameterList.hpp>

namespace Isph {

struct SpeciesSettings {
  double diffusivity = 0.01;
  double theta = 0.5;
  int axis = 1;                          ///< the two streams meet across this axis
  double interface = 0.5, width = 0.02;  ///< at this coordinate, over this width (tanh profile)
  double time_end = 1.0;                 ///< the mixing index is sampled at time_end / 2^k, k = 5 ... 0
  Teuchos::ParameterList solver;         ///< solver.species
};

}  // namespace Isph
