// SPDX-License-Identifier: BSD-3-Clause
// Scene cavity_2d: the lid-driven cavity (walls all round, the lid y = L moving at U), against
// Ghia, Ghia & Shin (1982) on the vertical centreline (references/Ghia.hpp).
#include "../FlowScene.hpp"
#include "../pieces/TableReferences.hpp"
#include "../pieces/WalledBox.hpp"

namespace Isph {

std::unique_ptr<Scene> makeCavityScene() {
  FlowSceneSpec<2> spec{"cavity_2d", "2D lid-driven cavity, against Ghia et al. (1982) on the vertical centreline", Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) {
    flowParameters(p, 1.0, 30.0, 64, "particles along the cavity side");
    wallParameters(p);
    p.sublist("fluid").remove("viscosity");  // nu = U L / Re
    p.set("reynolds", 100.0, "Reynolds number U L / nu (Ghia et al. tables at 100, 400, 1000)");
    p.sublist("cavity").set("side", 1.0, "side L of the square cavity");
    p.sublist("flow").set("lid_velocity", 1.0, "velocity U of the lid (the wall y = L)");
    p.sublist("shifting").set("coefficient", 0.02, "Xu et al. particle shifting coefficient C (0: off)");
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const double L = d.sublist("cavity").get<double>("side"), U = d.sublist("flow").get<double>("lid_velocity"), Re = d.get<double>("reynolds");
    require(L > 0.0 && std::isfinite(L), "cavity.side must be > 0");
    require(U > 0.0 && std::isfinite(U), "flow.lid_velocity must be > 0");
    require(Re > 0.0 && Re <= 1e5, "reynolds must be in (0, 1e5]");
    s.viscosity = U * L / Re;
    const double dx = L / s.resolution, lid[3] = {U, 0.0, 0.0};
    const double extent[2] = {L, L};
    const bool walled[2] = {true, true};
    auto box = std::make_unique<WalledBox<2>>(s, dx, extent, walled, L);
    for (const Solid& wall : {plane(2, 0, 0.0, 1), plane(2, 0, L, -1), plane(2, 1, 0.0, 1), plane(2, 1, L, -1, lid)})
      box->add(wall);  // side walls own the corners
    FlowCase<2> c;
    c.speed = U;
    c.reynolds = Re;
    c.energy = EnergyKind::Driven;
    c.reference = box->addDeckSolids(d, std::make_unique<GhiaReference>(L, U, dx, Re));
    c.geometry = std::move(box);
    return c;
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
