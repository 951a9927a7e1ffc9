// SPDX-License-Identifier: BSD-3-Clause
// Scenes eof_channel_2d and eof_patterned_2d. eof_channel_2d: electro-osmotic flow in a slit, periodic along the field, started from
// rest; the walls' double layers (Poisson-Boltzmann by Newton, src/PoissonBoltzmann.hpp) feel
// the applied field (src/ElectrokineticForce.hpp), optionally with a pressure-driven part
// (flow.body_force). Against the steady Debye-Hueckel profile (references/DoubleLayers.hpp),
// exact for electrokinetics.model debye_huckel; in the thin-layer limit the core moves at the
// Helmholtz-Smoluchowski velocity -eps zeta E / mu. eof_patterned_2d: walls of zeta_0 cos(k x),
// whose slip drives recirculating cells (Ajdari), against the thin-layer Stokes solution.
// mixing_channel_2d: alternating patches, opposite across the channel, stir two streams of a
// passive species (src/PassiveSpecies.hpp).
#include "../FlowScene.hpp"
#include "../pieces/ExactReference.hpp"
#include "../pieces/WalledBox.hpp"
#include "ElectrokineticDeck.hpp"
#include <kernels/BandError.hpp>
#include <kernels/SlabSums.hpp>
#include <references/DoubleLayers.hpp>
#include <algorithm>

namespace Isph {

namespace {

/// The exact profile's errors, and the core's mean velocity (the middle half of the channel)
/// against the Helmholtz-Smoluchowski velocity, which it approaches in the thin-layer limit.
class EofReference : public ExactReference<2, DebyeHuckelEof> {
public:
  EofReference(const DebyeHuckelEof& f, std::string text) : ExactReference<2, DebyeHuckelEof>(f, ExactUse{false, true, 0.0}, std::move(text)), f_(f) {}
  void report(YamlNode& e, MPI_Comm comm, const Particles<2>& P, double t) const override {
    ExactReference<2, DebyeHuckelEof>::report(e, comm, P, t);
    SlabSum s = slabSums<ExecSpace, 2>(ExecSpace(), P.n_owned, Kokkos::View<const int*, MemSpace>(P.kind), ConstPointView<2, MemSpace>(P.x), 1, 0.25 * f_.H,
                                       0.75 * f_.H, ConstScalarView<MemSpace>(P.p), ConstPointView<2, MemSpace>(P.u), 0);
    MPI_Allreduce(MPI_IN_PLACE, &s.count, 3, MPI_DOUBLE, MPI_SUM, comm);
    e["slip_velocity"] = f_.U_eo;
    e["core_velocity"] = s.count > 0 ? s.u / s.count : 0.0;
  }

private:
  DebyeHuckelEof f_;
};

/// Ajdari's cells: the thin-layer solution to first order in lambda (the layers' displacement and
/// their inner profile) and its leading order (lambda -> 0): the velocity's errors and the stream
/// function's (carried by the wall-normal velocity, v = -dPsi/dx).
class CellsReference : public ExactReference<2, AjdariCells> {
public:
  explicit CellsReference(const AjdariCells& f)
      : ExactReference<2, AjdariCells>(f, ExactUse{false, true, 0.0}, "Ajdari's cells: the thin-layer Stokes solution to first order in lambda (README)"),
        f_(f) {}
  void report(YamlNode& e, MPI_Comm comm, const Particles<2>& P, double t) const override {
    ExactReference<2, AjdariCells>::report(e, comm, P, t);
    auto errors = [&](const AjdariCells& cells, double lo, double hi) {
      BandErrorSums s = bandErrorSums<ExecSpace, 2>(ExecSpace(), P.n_owned, cells, 0.0, Kokkos::View<const int*, MemSpace>(P.kind),
                                                    ConstPointView<2, MemSpace>(P.x), ConstPointView<2, MemSpace>(P.u), 1, lo, hi, 1);
      MPI_Allreduce(MPI_IN_PLACE, &s.du2, BandErrorSums::n, MPI_DOUBLE, MPI_SUM, comm);
      return s;
    };
    AjdariCells leading = f_;
    leading.lambda = 0.0;
    const BandErrorSums first = errors(f_, -1e30, 1e30), zeroth = errors(leading, -1e30, 1e30);
    const BandErrorSums core = errors(f_, 5.0 * f_.lambda, f_.H - 5.0 * f_.lambda);
    e["stream_function_relative"] = std::sqrt(first.dc2 / first.c2);
    e["stream_function_relative_leading_order"] = std::sqrt(zeroth.dc2 / zeroth.c2);
    e["core_velocity_relative"] = std::sqrt(core.du2 / core.u2);  // five Debye lengths from the walls
    e["slip_amplitude"] = f_.U;
  }

private:
  AjdariCells f_;
};

/// The slit's geometry and electrokinetics from the deck (channel.*, electrokinetics.*).
struct Slit {
  std::unique_ptr<WalledBox<2>> box;
  ElectrokineticSettings ek;
  double H = 1.0, length = 0.5;
};

Slit slit(const FlowSettings& s, const Teuchos::ParameterList& d) {
  Slit sl;
  sl.ek = readElectrokinetics(d);
  readElectroosmosis(d, sl.ek);
  sl.H = d.sublist("channel").get<double>("width");
  sl.length = d.sublist("channel").get<double>("length") * sl.H;
  require(sl.H > 0.0 && std::isfinite(sl.H), "channel.width must be > 0");
  require(sl.length > 0.0 && std::isfinite(sl.length), "channel.length must be > 0");
  requirePatternFits(d, sl.ek, sl.length);
  const double extent[2] = {sl.length, sl.H};
  const bool walled[2] = {false, true};
  sl.box = std::make_unique<WalledBox<2>>(s, sl.H / s.resolution, extent, walled, sl.H);
  sl.box->add(plane(2, 1, 0.0, 1));
  sl.box->add(plane(2, 1, sl.H, -1));
  return sl;
}

void slitKeys(Teuchos::ParameterList& p, double time_end, double length, const std::string& length_doc) {
  flowParameters(p, 1.0, time_end, 40, "particles across the channel width");
  wallParameters(p);
  p.sublist("channel").set("width", 1.0, "distance H between the plates");
  p.sublist("channel").set("length", length, length_doc);
}

/// The case of a slit driven at `speed` (the electrokinetics piece on), against `reference`
/// (unless the deck adds solids).
FlowCase<2> slitCase(Slit& sl, const FlowSettings& s, const Teuchos::ParameterList& d, double speed, std::unique_ptr<CaseReference<2>> reference) {
  FlowCase<2> c;
  c.speed = speed;
  c.reynolds = speed * sl.H / s.viscosity;
  c.energy = EnergyKind::Driven;
  c.electrokinetics = sl.ek;
  c.reference = sl.box->addDeckSolids(d, std::move(reference));
  c.geometry = std::move(sl.box);
  return c;
}

/// A slit scene's entry: walled, resolution across the channel, zeta patches as maps.
FlowSceneSpec<2> slitSpec(std::string name, std::string description) {
  FlowSceneSpec<2> spec{std::move(name), std::move(description), Boundaries::Walled};
  spec.resolution_unit = "particles across the channel";
  spec.free_sublists = {"patches"};
  return spec;
}

}  // namespace

std::unique_ptr<Scene> makeEofPatternedScene() {
  FlowSceneSpec<2> spec =
      slitSpec("eof_patterned_2d", "2D electro-osmosis over walls of zeta = zeta_0 cos(k x) (Ajdari's recirculating cells), against the thin-layer Stokes "
                                   "solution");
  spec.keys = [](Teuchos::ParameterList& p) {
    slitKeys(p, 1.5, 2.0, "periodic length along the walls, in widths (a whole number of pattern wavelengths)");
    p.sublist("particles").set("move", std::string("fixed"));  // Stokes cells: the Eulerian form, the layer solved once
    p.sublist("time").set("theta", 1.0);                       // backward Euler to the steady state
    p.sublist("time").set("dt", 0.05);
    electrokineticParameters(p, 0.02, 0.0, true, 0.0);
    p.sublist("electrokinetics").set("model", std::string("debye_huckel"));
    p.sublist("electrokinetics").sublist("zeta").set("pattern", std::string("cosine"));
    p.sublist("electrokinetics").sublist("zeta").set("amplitude", -1.0);
    p.sublist("electrokinetics").sublist("zeta").set("wavelength", 2.0);
    electroosmosisParameters(p, 0.01);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    Slit sl = slit(s, d);
    const ElectrokineticSettings& ek = sl.ek;
    const bool exact = ek.wavelength > 0.0 && !ek.wall.square && ek.zeta[0] == 0.0 && ek.zeta[1] == 0.0 && ek.wall.phase[1] == 0.0 && ek.field[1] == 0.0;
    const AjdariCells cells{ek.wall.wavenumber, sl.H, -ek.permittivity * ek.wall.amplitude[0] * ek.thermal_voltage * ek.field[0] / (s.density * s.viscosity),
                            ek.pb.debye_length};
    const double speed = std::max(cells.speed(), std::abs(ek.slipVelocity(s.density, s.viscosity)));
    require(speed > 0.0, "nothing drives the flow: set electrokinetics.field.x and a wall zeta (amplitude or base)");
    return slitCase(sl, s, d, speed,
                    exact ? std::unique_ptr<CaseReference<2>>(std::make_unique<CellsReference>(cells))
                          : std::make_unique<NoReference<2>>("none: Ajdari's cells need a cosine pattern of zero base on both walls in phase, and field.y = 0",
                                                             "no exact profile for this setting"));
  };
  return makeFlowScene(std::move(spec));
}

std::unique_ptr<Scene> makeMixingChannelScene() {
  FlowSceneSpec<2> spec =
      slitSpec("mixing_channel_2d", "2D electrokinetic mixing: walls of alternating zeta patches (opposite across the channel) in a field stir two streams of "
                                    "a passive species; mixing index against time");
  spec.keys = [](Teuchos::ParameterList& p) {
    slitKeys(p, 4.0, 2.0, "periodic length along the walls, in widths (a whole number of pattern wavelengths)");
    p.sublist("particles").set("move", std::string("fixed"));  // the Eulerian form: the species' advection in its rows
    p.sublist("time").set("cfl", 0.5);
    electrokineticParameters(p, 0.05, 0.0, true, 0.0);
    Teuchos::ParameterList& z = p.sublist("electrokinetics").sublist("zeta");
    z.set("pattern", std::string("square"));
    z.set("amplitude", -1.0);
    z.set("wavelength", 1.0);
    z.set("upper_shift", 0.5);
    electroosmosisParameters(p, 1.0);
    speciesParameters(p, 0.01);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    Slit sl = slit(s, d);
    const ElectrokineticSettings& ek = sl.ek;
    const double slip = std::abs(ek.permittivity * ek.thermal_voltage * ek.field[0] / (s.density * s.viscosity)) *
                        std::max({std::abs(ek.zeta[0]) + std::abs(ek.wall.amplitude[0]), std::abs(ek.zeta[1]) + std::abs(ek.wall.amplitude[1])});
    require(slip > 0.0, "nothing drives the flow: set electrokinetics.field.x and a wall zeta (amplitude or base)");
    SpeciesSettings species = readSpecies(d, s, sl.H, sl.box->spacing());
    FlowCase<2> c =
        slitCase(sl, s, d, slip,
                 std::make_unique<NoReference<2>>("none: the mixing index is the result (species.mixing_index)", "no exact field for the stirred channel"));
    c.species = species;
    return c;
  };
  return makeFlowScene(std::move(spec));
}

std::unique_ptr<Scene> makeEofChannelScene() {
  FlowSceneSpec<2> spec =
      slitSpec("eof_channel_2d", "2D electro-osmotic flow between charged plates (Debye layers by Poisson-Boltzmann, applied field), against the "
                                 "Debye-Hueckel profile");
  spec.keys = [](Teuchos::ParameterList& p) {
    slitKeys(p, 1.5, 0.5, "periodic length along the flow, in widths (at least two kernel supports plus skin)");
    p.sublist("flow").set("body_force", 0.0, "acceleration F along the channel: a pressure-driven part (u_max = F H^2 / (8 nu))");
    electrokineticParameters(p, 0.1, -1.0, true, -1.0);
    p.sublist("electrokinetics").set("model", std::string("debye_huckel"));
    electroosmosisParameters(p, 1.0);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    Slit sl = slit(s, d);
    const ElectrokineticSettings& ek = sl.ek;
    const double F = d.sublist("flow").get<double>("body_force");
    require(std::isfinite(F), "flow.body_force must be finite");
    const DebyeHuckelEof field{1.0 / ek.pb.debye_length, sl.H, ek.slipVelocity(s.density, s.viscosity), F, s.viscosity};
    require(field.speed() > 0.0, "nothing drives the flow: set electrokinetics.field.x and a wall zeta, or flow.body_force");
    const bool exact = ek.pb.linear && ek.zeta[0] == ek.zeta[1] && ek.wavelength == 0.0 && ek.field[1] == 0.0;
    FlowCase<2> c =
        slitCase(sl, s, d, field.speed(),
                 exact ? std::unique_ptr<CaseReference<2>>(std::make_unique<EofReference>(
                             field, "steady electro-osmotic (+ Poiseuille) profile of Debye-Hueckel layers (docs/REFERENCES.md §6)"))
                       : std::make_unique<NoReference<2>>("none: the Debye-Hueckel profile needs model debye_huckel, equal wall potentials and field.y = 0",
                                                          "no exact profile for this setting"));
    c.body_force[0] = F;
    return c;
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
