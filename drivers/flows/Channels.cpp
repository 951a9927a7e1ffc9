// SPDX-License-Identifier: BSD-3-Clause
// Scenes poiseuille_2d, couette_2d, slip_channel_2d and duct_3d: flows between walls, periodic
// along the flow, started from rest, against series solutions (references/ChannelFlows.hpp).
// Wall particles in layers one kernel support thick, Morris mirroring in the velocity rows,
// homogeneous Neumann pressure (docs/METHOD.md §3).
#include "../FlowScene.hpp"
#include "../pieces/ExactReference.hpp"
#include "../pieces/WalledBox.hpp"
#include <references/ChannelFlows.hpp>

namespace Isph {

namespace {

/// The channel's (or duct's) keys: width, periodic length, and what drives it.
enum class Drive { BodyForce, MovingWall };

void channelKeys(Teuchos::ParameterList& p, bool duct, Drive drive, double time_end, int resolution) {
  flowParameters(p, 1.0, time_end, resolution, "particles across the channel width");
  wallParameters(p);
  Teuchos::ParameterList& c = p.sublist(duct ? "duct" : "channel");
  c.set("width", 1.0, duct ? "side W of the square duct's cross-section" : "distance H between the plates");
  c.set("length", 0.5, "periodic length along the flow, in widths (at least two kernel supports plus skin)");
  if (drive == Drive::MovingWall)
    p.sublist("flow").set("wall_velocity", 1.0, "velocity V0 of the upper plate (from t = 0)");
  else
    p.sublist("flow").set("body_force", 8.0, "acceleration F along the channel (u_max = F H^2 / (8 nu) between plates)");
}

/// Plates at y = 0 and y = H (and x = 0, W for the duct), periodic along the flow; the flow
/// axis is x (2D) or z (duct). `top_velocity` moves the upper plate; `slip` < 0: no-slip.
template <int Dim> struct Channel {
  std::unique_ptr<WalledBox<Dim>> box;
  double width = 1.0, body_force = 0.0;
};

template <int Dim>
Channel<Dim> channel(const FlowSettings& s, const Teuchos::ParameterList& d, Drive drive, const double (&top_velocity)[3], double slip, FlowCase<Dim>& c) {
  constexpr bool duct = Dim == 3;
  const char* name = duct ? "duct" : "channel";
  const auto& keys = d.sublist(name);
  Channel<Dim> ch;
  ch.width = keys.get<double>("width");
  const double H = ch.width, len = keys.get<double>("length") * H;
  require(H > 0.0 && std::isfinite(H), std::string(name) + ".width must be > 0");
  require(len > 0.0 && std::isfinite(len), std::string(name) + ".length must be > 0");
  const int flow_axis = duct ? 2 : 0;
  double extent[Dim];
  bool walled[Dim];
  for (int a = 0; a < Dim; ++a) {
    extent[a] = a == flow_axis ? len : H;
    walled[a] = a == 1 || (duct && a == 0);
  }
  if (drive == Drive::BodyForce) {
    ch.body_force = c.body_force[flow_axis] = d.sublist("flow").get<double>("body_force");
    require(std::isfinite(ch.body_force) && ch.body_force > 0.0, "flow.body_force must be > 0");
  }
  ch.box = std::make_unique<WalledBox<Dim>>(s, H / s.resolution, extent, walled, H);
  ch.box->add(plane(Dim, 1, 0.0, 1, {0, 0, 0}, slip));
  ch.box->add(plane(Dim, 1, H, -1, top_velocity, slip));
  if (duct) {
    ch.box->add(plane(Dim, 0, 0.0, 1));
    ch.box->add(plane(Dim, 0, H, -1));
  }
  return ch;
}

/// The case: the channel, its reference, and the deck's extra solids (which void the reference).
template <int Dim, class Field>
FlowCase<Dim> channelCase(FlowCase<Dim> c, Channel<Dim> ch, const FlowSettings& s, const Teuchos::ParameterList& deck, const Field& field, ExactUse use,
                          const char* text) {
  c.speed = field.speed();
  c.reynolds = c.speed * ch.width / s.viscosity;
  c.energy = EnergyKind::Driven;
  c.reference = ch.box->addDeckSolids(deck, std::make_unique<ExactReference<Dim, Field>>(field, use, text));
  c.geometry = std::move(ch.box);
  return c;
}

const double at_rest[3] = {0.0, 0.0, 0.0};

}  // namespace

std::unique_ptr<Scene> makePoiseuilleScene() {
  FlowSceneSpec<2> spec{"poiseuille_2d", "2D Poiseuille start-up between no-slip plates (body force), against the series solution", Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) { channelKeys(p, false, Drive::BodyForce, 1.0, 40); };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    FlowCase<2> c;
    auto ch = channel<2>(s, d, Drive::BodyForce, at_rest, -1.0, c);
    const PoiseuilleStartup field{ch.body_force, s.viscosity, ch.width};
    return channelCase(std::move(c), std::move(ch), s, d, field, ExactUse{false, false, s.time_end},
                       "start-up Poiseuille series (docs/REFERENCES.md §4); error.history at t_end / 2^k");
  };
  return makeFlowScene(std::move(spec));
}

std::unique_ptr<Scene> makeCouetteScene() {
  FlowSceneSpec<2> spec{"couette_2d", "2D Couette start-up (upper plate moved from t = 0), against the series solution", Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) { channelKeys(p, false, Drive::MovingWall, 1.0, 40); };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const double top[3] = {d.sublist("flow").get<double>("wall_velocity"), 0.0, 0.0};
    require(std::isfinite(top[0]) && top[0] != 0.0, "flow.wall_velocity must be nonzero");
    FlowCase<2> c;
    auto ch = channel<2>(s, d, Drive::MovingWall, top, -1.0, c);
    const CouetteStartup field{top[0], s.viscosity, ch.width};
    return channelCase(std::move(c), std::move(ch), s, d, field, ExactUse{false, false, s.time_end},
                       "start-up Couette series (docs/REFERENCES.md §4); error.history at t_end / 2^k");
  };
  return makeFlowScene(std::move(spec));
}

std::unique_ptr<Scene> makeSlipChannelScene() {
  FlowSceneSpec<2> spec{"slip_channel_2d", "2D channel with partial-slip (Robin) plates, against the steady slip-Poiseuille profile", Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) {
    channelKeys(p, false, Drive::BodyForce, 1.5, 40);
    p.sublist("walls").set("slip", 10.0, "Robin coefficient beta of both plates, -du/dn = beta u (1/length; large: no-slip)");
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const double slip = d.sublist("walls").get<double>("slip");
    FlowCase<2> c;
    auto ch = channel<2>(s, d, Drive::BodyForce, at_rest, slip, c);
    require(slip > 0.0 && std::isfinite(slip), "walls.slip must be > 0 (1/length)");
    const SlipPoiseuille field{ch.body_force, s.viscosity, ch.width, slip};
    return channelCase(std::move(c), std::move(ch), s, d, field, ExactUse{false, true, 0.0},
                       "steady slip Poiseuille u = F/(2 nu) [y (H - y) + H/beta] (the run must reach steady state)");
  };
  return makeFlowScene(std::move(spec));
}

std::unique_ptr<Scene> makeDuctScene() {
  FlowSceneSpec<3> spec{"duct_3d", "3D start-up flow in a square duct (periodic along z), against the double series solution", Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) { channelKeys(p, true, Drive::BodyForce, 0.5, 16); };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    FlowCase<3> c;
    auto ch = channel<3>(s, d, Drive::BodyForce, at_rest, -1.0, c);
    const DuctStartup field{ch.body_force, s.viscosity, ch.width, ch.width};
    return channelCase(std::move(c), std::move(ch), s, d, field, ExactUse{false, false, s.time_end},
                       "start-up square-duct double series; error.history at t_end / 2^k");
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
