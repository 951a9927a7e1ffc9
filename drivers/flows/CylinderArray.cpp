// SPDX-License-Identifier: BSD-3-Clause
// Scene cylinder_array_2d: Stokes flow through a periodic square array of cylinders driven by a
// body force, its drag against Sangani & Acrivos (1982) (references/SanganiAcrivos.hpp).
#include "../FlowScene.hpp"
#include "../pieces/TableReferences.hpp"
#include "../pieces/WalledBox.hpp"

namespace Isph {

std::unique_ptr<Scene> makeCylinderArrayScene() {
  FlowSceneSpec<2> spec{"cylinder_array_2d", "Stokes flow through a periodic square array of cylinders, drag against Sangani & Acrivos (1982)",
                        Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) {
    flowParameters(p, 1.0, 0.3, 40, "particles along the array cell's side");
    wallParameters(p);
    p.sublist("cell").set("side", 1.0, "side L of the periodic array cell");
    p.sublist("cylinder").set("solid_fraction", 0.1, "pi a^2 / L^2 (Sangani & Acrivos: 0.05, 0.1, 0.2, 0.3, 0.4, 0.5)");
    p.sublist("flow").set("body_force", 1.0, "acceleration g along x driving the flow (Stokes flow: keep g L^3 / nu^2 small)");
    p.sublist("time").set("theta", 1.0, "backward Euler: the run marches to the steady Stokes flow");
    p.sublist("time").set("dt", 0.01, "time step");
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const double L = d.sublist("cell").get<double>("side"), c = d.sublist("cylinder").get<double>("solid_fraction"),
                 g = d.sublist("flow").get<double>("body_force");
    require(L > 0.0 && std::isfinite(L), "cell.side must be > 0");
    require(c > 0.0 && c < M_PI / 4.0, "cylinder.solid_fraction must be in (0, pi/4) (touching cylinders at pi/4)");
    require(g > 0.0 && std::isfinite(g), "flow.body_force must be > 0");
    const double dx = L / s.resolution;
    const double extent[2] = {L, L};
    const bool walled[2] = {false, false};  // periodic cell; the cylinder is the only wall
    auto box = std::make_unique<WalledBox<2>>(s, dx, extent, walled, L);
    Solid cyl;
    cyl.type = Solid::Cylinder;
    cyl.a[0] = cyl.a[1] = 0.5 * L;
    cyl.radius = L * std::sqrt(c / M_PI);
    require(cyl.radius >= 2.0 * dx, "the cylinder radius is below two spacings: raise resolution");
    box->add(cyl);
    FlowCase<2> fc;
    fc.body_force[0] = g;
    // Hasimoto's dilute estimate of the superficial velocity, the scale for time steps and checks
    fc.speed = g * L * L / (4.0 * M_PI * s.viscosity) * std::max(0.05, std::log(1.0 / std::sqrt(c)) - 0.738 + c);
    fc.reynolds = fc.speed * L / s.viscosity;
    fc.energy = EnergyKind::Driven;
    fc.reference = box->addDeckSolids(d, std::make_unique<DragReference>(L, c, g, s.viscosity));
    fc.geometry = std::move(box);
    return fc;
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
