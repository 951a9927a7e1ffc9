// SPDX-License-Identifier: BSD-3-Clause
// Scene open_channel_2d: a channel between no-slip plates y = 0 and y = H with an inflow at x = 0
// (a prescribed velocity: the developed profile or a plug) and an outflow at x = L (p = 0),
// started from rest, against steady Poiseuille flow (references/ChannelFlows.hpp). The first
// scene with open boundaries (src/Particles.hpp, kernels/OpenBoundaries.hpp): the pressure is fixed
// at the outflow, so the Poisson system is regular (no pinned row, no mean removed).
#include "../FlowScene.hpp"
#include "../pieces/ExactReference.hpp"
#include "../pieces/WalledBox.hpp"
#include <references/ChannelFlows.hpp>
#include <src/Choice.hpp>

namespace Isph {

namespace {

enum class InflowProfile { Developed, Plug };

const Choices<InflowProfile>& inflowProfiles() {
  static const Choices<InflowProfile> v{{"developed", InflowProfile::Developed}, {"plug", InflowProfile::Plug}};
  return v;
}

InflowProfile inflowProfile(const Teuchos::ParameterList& d) {
  const std::string name = d.sublist("inflow").get<std::string>("profile");
  for (const auto& [key, profile] : inflowProfiles())
    if (key == name) return profile;
  require(false, "inflow.profile must be " + describeChoices(inflowProfiles()) + ", got '" + name + "'");
  return InflowProfile::Plug;
}

/// An open boundary's plane at x_axis = at, its normal `side` into the fluid.
Solid openPlane(int axis, double at, int side, Kind kind) {
  Solid s = plane(2, axis, at, side);
  s.kind = static_cast<int>(kind);
  return s;
}

}  // namespace

std::unique_ptr<Scene> makeOpenChannelScene() {
  FlowSceneSpec<2> spec{"open_channel_2d", "2D channel with an inflow (prescribed velocity) and an outflow (p = 0), against steady Poiseuille flow",
                        Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) {
    flowParameters(p, 1.0, 1.0, 20, "particles across the channel width");
    wallParameters(p);
    p.sublist("particles").set("move", std::string("fixed"), "fixed (open boundaries neither create nor remove particles, so they stay on their lattice)");
    Teuchos::ParameterList& c = p.sublist("channel");
    c.set("width", 1.0, "distance H between the plates");
    c.set("length", 2.0, "length L from the inflow to the outflow, in widths");
    p.sublist("flow").set("mean_velocity", 1.0, "mean inflow velocity U (flow rate U H; Reynolds number U H / nu)");
    p.sublist("inflow").set("profile", std::string("developed"),
                            "developed (the Poiseuille profile 6 U y (H - y) / H^2: the reference applies everywhere) or plug (U across; no reference)");
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const auto& keys = d.sublist("channel");
    const double H = keys.get<double>("width"), L = keys.get<double>("length") * H, U = d.sublist("flow").get<double>("mean_velocity");
    require(H > 0.0 && std::isfinite(H), "channel.width must be > 0");
    require(L > 0.0 && std::isfinite(L), "channel.length must be > 0");
    require(U > 0.0 && std::isfinite(U), "flow.mean_velocity must be > 0");
    require(s.motion == Motion::Fixed, "particles.move must be fixed in open_channel_2d: open boundaries neither create nor remove particles");
    const InflowProfile profile = inflowProfile(d);
    const double dx = H / s.resolution, extent[2] = {L, H};
    const bool walled[2] = {true, true};
    auto box = std::make_unique<WalledBox<2>>(s, dx, extent, walled, H);
    box->add(plane(2, 1, 0.0, 1));  // the plates first: they own the corners
    box->add(plane(2, 1, H, -1));
    Solid in = openPlane(0, 0.0, 1, Kind::Inflow);
    in.velocity[0] = U;
    in.profile = profile == InflowProfile::Developed ? 1 : 0;
    in.span[1] = H;
    box->add(in);
    box->add(openPlane(0, L, -1, Kind::Outflow));
    FlowCase<2> c;
    const OpenPoiseuille field{U, s.viscosity, s.density, H, L};
    c.speed = field.speed();
    c.reynolds = U * H / s.viscosity;
    c.energy = EnergyKind::Driven;
    c.open_boundaries = true;
    std::unique_ptr<CaseReference<2>> reference;
    if (profile == InflowProfile::Developed)
      reference = std::make_unique<ExactReference<2, OpenPoiseuille>>(
          field, ExactUse{false, true, 0.0}, "steady Poiseuille u = 6 U y (H - y) / H^2, p = 12 rho nu U (L - x) / H^2 (the run must reach steady state)");
    else
      reference = std::make_unique<NoReference<2>>("none: a plug inflow develops over an entrance length", "");
    c.reference = box->addDeckSolids(d, std::move(reference));
    c.geometry = std::move(box);
    return c;
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
