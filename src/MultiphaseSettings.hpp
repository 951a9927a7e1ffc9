// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The multiphase piece's settings (src/Multiphase.hpp), checked by the deck
/// (drivers/multiphase/MultiphaseDeck.hpp), and what the piece measures of the second fluid
/// after every step (SecondFluidHistory: its report section, and a scene's reference reads it).
#include <kernels/PhaseProperties.hpp>
#include <limits>
#include <memory>

namespace Isph {

enum class SurfaceTensionModel { Csf, Pairwise };

/// The second fluid (colour 1) after every step: volume, centroid, mean velocity, circularity
/// (2D: the perimeter of the circle of equal area over the interface's length; 3D: sphericity),
/// its smallest value and the largest rise velocity (the mean velocity against gravity, along
/// the last axis) with their times.
struct SecondFluidHistory {
  struct Sample {
    double t = 0.0, volume = 0.0, centroid[3] = {0.0, 0.0, 0.0}, velocity[3] = {0.0, 0.0, 0.0}, interface = 0.0, circularity = 0.0;
  };
  Sample first, last;
  int samples = 0;
  double circularity_min = std::numeric_limits<double>::infinity(), t_circularity_min = 0.0;
  double rise_max = -std::numeric_limits<double>::infinity(), t_rise_max = 0.0;

  void add(const Sample& s, int dim) {
    if (samples++ == 0) first = s;
    last = s;
    if (s.circularity < circularity_min) {
      circularity_min = s.circularity;
      t_circularity_min = s.t;
    }
    if (s.velocity[dim - 1] > rise_max) {
      rise_max = s.velocity[dim - 1];
      t_rise_max = s.t;
    }
  }
};

struct MultiphaseSettings {
  FluidPair fluids;    ///< 0: the deck's fluid (fluid.*), 1: the second (multiphase.second.*)
  double sigma = 0.0;  ///< surface tension coefficient
  SurfaceTensionModel model = SurfaceTensionModel::Csf;
  /// pairwise: Shepard passes over the pairs' stress before its divergence
  int pairwise_smoothing = 3;
  double normal_threshold = 1e-4;  ///< |grad c~| h below this: no normal (and no curvature) there
  double spacing = 1.0;            ///< the particle spacing, for the capillary time-step limit
  /// gravity g along -y (2D) or -z (3D); the step's pressure is then p - rho1 g . x, and the
  /// fluids feel the buoyancy (1 - rho1 / rho) g (zero in the first fluid)
  double gravity = 0.0;
  /// the contact angle at the walls through the second fluid, radians (0: none imposed; the
  /// normals near walls are then the colour's own)
  double contact_angle = 0.0;
  /// filled by the piece, shared with whoever holds a copy of these settings (the scene's reference)
  std::shared_ptr<SecondFluidHistory> history = std::make_shared<SecondFluidHistory>();
  double rho0() const { return fluids.density[0]; }
  double nu0() const { return fluids.viscosity[0] / fluids.density[0]; }
};

}  // namespace Isph
