// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The electrokinetics piece's settings, checked by the deck (drivers/electrokinetic/):
/// the electrolyte's double layer (Poisson-Boltzmann, src/PoissonBoltzmann.hpp), the walls'
/// zeta potential or charge, and the applied field whose force on the layer's charge drives
/// electro-osmotic flow (src/ElectrokineticForce.hpp). Potentials in thermal voltages
/// k_B T / z e (thermal_voltage of them in the deck's units), lengths in the scene's.
#include <Teuchos_ParameterList.hpp>
#include <kernels/ScalarWallRows.hpp>
#include <kernels/WallPotential.hpp>

namespace Isph {

struct PbSettings {
  double debye_length = 0.05;
  bool linear = false;  ///< Debye-Hueckel (g(psi) = psi) instead of sinh
  ScalarWall walls = ScalarWall::Dirichlet;
  double newton_tolerance = 1e-10;  ///< on max |delta psi| (thermal voltages)
  int newton_max_iterations = 20;
};

struct ElectrokineticSettings {
  PbSettings pb;
  /// What the walls' particles hold: zeta (Dirichlet), or with charged walls the normal
  /// derivative into the fluid, -sigma / lambda_D (Neumann; sigma in units of eps k_B T / (z e lambda_D)).
  WallPotential wall;
  double zeta[2] = {0.0, 0.0};    ///< [lower, upper] wall potentials (their base, with a pattern; charged walls: Grahame's zeta = 2 asinh(sigma / 2))
  double wavelength = 0.0;        ///< > 0: the walls' zeta pattern (wall.amplitude, wall.wavenumber) has this wavelength
  double charge[2] = {0.0, 0.0};  ///< surface charges (charged walls)
  Teuchos::ParameterList solver;  ///< solver.potential
  // the applied field and the electrolyte's constants (flow scenes)
  double field[3] = {0.0, 0.0, 0.0};  ///< E (the deck's potential units per length)
  double permittivity = 1.0;          ///< epsilon
  double thermal_voltage = 1.0;       ///< k_B T / z e in the deck's potential units
  bool si = false;                    ///< electrokinetics.units: si (the three above and the Debye length from the electrolyte)
  /// The Helmholtz-Smoluchowski velocity of the lower wall, -eps zeta E_x / mu.
  double slipVelocity(double density, double viscosity) const { return -permittivity * zeta[0] * thermal_voltage * field[0] / (density * viscosity); }
};

}  // namespace Isph
