// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The multiphase piece's keys (multiphase.*), declared with a scene's defaults and read
/// into settings, checked (DeckError naming the key). The first fluid is the deck's fluid.*
/// (density, kinematic viscosity); multiphase.second is the other one.
#include "../FlowDeck.hpp"
#include <src/MultiphaseSettings.hpp>
#include <cmath>
#include <string>

namespace Isph {

inline const Choices<SurfaceTensionModel>& surfaceTensionModels() {
  static const Choices<SurfaceTensionModel> c{{"csf", SurfaceTensionModel::Csf}, {"pairwise", SurfaceTensionModel::Pairwise}};
  return c;
}

inline void multiphaseParameters(Teuchos::ParameterList& p, double density, double viscosity, double sigma, double gravity = 0.0) {
  Teuchos::ParameterList& m = p.sublist("multiphase");
  m.set("gravity", gravity,
        "gravity g (>= 0) along -y (2D) or -z (3D): the fluids feel (1 - rho1 / rho) g and the pressure reported is p - rho1 g . x (rho1 = fluid.density)");
  m.sublist("second").set("density", density, "density of the second fluid (the droplet or bubble; > 0); the first is fluid.density");
  m.sublist("second").set("viscosity", viscosity, "kinematic viscosity of the second fluid (> 0); the first is fluid.viscosity");
  Teuchos::ParameterList& st = m.sublist("surface_tension");
  st.set("model", std::string("csf"),
         "csf: the continuum surface force sigma kappa (1/rho) grad c, the curvature kappa from the smoothed colour c~'s normals; pairwise: forces between "
         "particles of different fluids, s cos(3 pi r / 2H) within the support H, s from sigma (kernels/PairwiseForce.hpp)");
  st.set("coefficient", sigma, "surface tension coefficient sigma (force/length; >= 0)");
  st.set(
      "smoothing", 3,
      "pairwise (csf ignores it): passes of the kernel's Shepard mean over the pairs' stress before its divergence (0 to 6; fewer: larger spurious currents, "
      "unstable at 0 and 1 by t = 1 at 64 across)");
  st.set("normal_threshold", 1e-4, "no interface normal (and no curvature) where |grad c~| h is below this (0 to 1)");
}

inline MultiphaseSettings readMultiphase(const FlowSettings& s, const Teuchos::ParameterList& deck, double dx) {
  const Teuchos::ParameterList& m = deck.sublist("multiphase");
  MultiphaseSettings r;
  const double rho2 = m.sublist("second").get<double>("density"), nu2 = m.sublist("second").get<double>("viscosity");
  require(std::isfinite(s.density) && s.density > 0.0, "fluid.density must be > 0 (the first fluid), got " + std::to_string(s.density));
  require(std::isfinite(rho2) && rho2 > 0.0, "multiphase.second.density must be > 0, got " + std::to_string(rho2));
  require(std::isfinite(nu2) && nu2 > 0.0, "multiphase.second.viscosity must be > 0 (kinematic), got " + std::to_string(nu2));
  require(s.viscosity > 0.0, "fluid.viscosity must be > 0 with two fluids");
  r.fluids.density[0] = s.density;
  r.fluids.density[1] = rho2;
  r.fluids.viscosity[0] = s.density * s.viscosity;
  r.fluids.viscosity[1] = rho2 * nu2;
  const Teuchos::ParameterList& st = m.sublist("surface_tension");
  try {
    r.model = choose("multiphase.surface_tension.model", st.get<std::string>("model"), surfaceTensionModels());
  } catch (const std::invalid_argument& x) {
    throw DeckError(x.what());
  }
  r.sigma = st.get<double>("coefficient");
  require(std::isfinite(r.sigma) && r.sigma >= 0.0, "multiphase.surface_tension.coefficient must be >= 0, got " + std::to_string(r.sigma));
  r.pairwise_smoothing = st.get<int>("smoothing");
  require(r.pairwise_smoothing >= 0 && r.pairwise_smoothing <= 6,
          "multiphase.surface_tension.smoothing must be 0 to 6 (passes), got " + std::to_string(r.pairwise_smoothing));
  r.normal_threshold = st.get<double>("normal_threshold");
  require(r.normal_threshold > 0.0 && r.normal_threshold < 1.0, "multiphase.surface_tension.normal_threshold must be in (0, 1)");
  require(s.mls_order == 0, "discretization.operators: mls is not available with two fluids yet (sph_corrected)");
  r.gravity = m.get<double>("gravity");
  require(std::isfinite(r.gravity) && r.gravity >= 0.0, "multiphase.gravity must be >= 0 (it acts along -y in 2D, -z in 3D), got " + std::to_string(r.gravity));
  r.spacing = dx;
  return r;
}

}  // namespace Isph
