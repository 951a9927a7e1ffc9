// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The electrokinetics piece's keys (electrokinetics.*, solver.potential), declared with
/// a scene's defaults and read into settings, checked (DeckError naming the key). Potentials
/// are in thermal voltages k_B T / z e, lengths in the scene's units.
#include "../FlowDeck.hpp"
#include "../SolidsDeck.hpp"
#include <src/Electrokinetics.hpp>
#include <src/SpeciesSettings.hpp>
#include <cmath>
#include <string>

namespace Isph {

enum class PbModelKind { Nonlinear, DebyeHuckel };
inline const Choices<PbModelKind>& pbModels() {
  static const Choices<PbModelKind> c{{"nonlinear", PbModelKind::Nonlinear}, {"debye_huckel", PbModelKind::DebyeHuckel}};
  return c;
}

enum class WallCharge { Zeta, Charge };
inline const Choices<WallCharge>& wallCharges() {
  static const Choices<WallCharge> c{{"zeta", WallCharge::Zeta}, {"charge", WallCharge::Charge}};
  return c;
}

/// `with_upper`: the scene's upper wall is charged (a channel); else it is the far field, psi = 0.
inline void electrokineticParameters(Teuchos::ParameterList& p, double debye_length, double zeta_lower, bool with_upper, double zeta_upper = 0.0) {
  Teuchos::ParameterList& e = p.sublist("electrokinetics");
  e.set("model", std::string("nonlinear"), "nonlinear (Poisson-Boltzmann, sinh) or debye_huckel (linearised: sinh psi -> psi)");
  e.set("units", std::string("thermal"),
        "thermal (potentials in thermal voltages k_B T / z e, debye_length as given) or si (volts, metres, V/m, C/m^2: the Debye length, thermal "
        "voltage and permittivity from electrolyte.*)");
  e.set("debye_length", debye_length, "units: thermal: Debye length 1/kappa of the electrolyte (length, > 0)");
  Teuchos::ParameterList& salt = e.sublist("electrolyte");
  salt.set("concentration", 1.0, "units: si: bulk concentration of the symmetric z:z salt, mol/m^3 (= mM; > 0)");
  salt.set("temperature", 298.15, "units: si: temperature, K (> 0)");
  salt.set("valence", 1, "units: si: the ions' valence z (>= 1)");
  salt.set("relative_permittivity", 78.5, "units: si: the solvent's relative permittivity (> 0; water at 25 C: 78.5)");
  e.set("walls", std::string("zeta"),
        "zeta (the walls' potential given: Dirichlet) or charge (their surface charge: Neumann, the potential's normal derivative -sigma / lambda_D)");
  e.sublist("zeta").set("lower", zeta_lower, "zeta potential of the lower wall (y = 0), in thermal voltages k_B T / z e (units: si: volts)");
  if (with_upper) e.sublist("zeta").set("upper", zeta_upper, "zeta potential of the upper wall, in thermal voltages (units: si: volts)");
  Teuchos::ParameterList& z = e.sublist("zeta");
  z.set("pattern", std::string("none"), "none, cosine or square: both walls' zeta varies along x as base + amplitude * cos(2 pi x / wavelength) or its sign");
  z.set("amplitude", 0.0, "pattern: its amplitude, thermal voltages (units: si: volts)");
  z.set("wavelength", 1.0, "pattern: its wavelength along x (length; the periodic length must hold a whole number of them)");
  z.set("upper_shift", 0.0, "pattern: the upper wall's shifted by this many wavelengths (0.5: opposite the lower's)");
  z.sublist("patches", false,
            "patches of a zeta of their own over base and pattern, each a map {wall: lower|upper, from: x0, to: x1, zeta: value} (0 <= x0 < x1 <= the "
            "periodic length; at most 8)");
  e.sublist("charge").set(
      "lower", 0.0,
      "walls: charge: surface charge sigma of the lower wall, in units of eps k_B T / (z e lambda_D) (Grahame: 2 sinh(zeta / 2); units: si: C/m^2)");
  if (with_upper) e.sublist("charge").set("upper", 0.0, "walls: charge: surface charge of the upper wall, same units (units: si: C/m^2)");
  e.sublist("newton").set("tolerance", 1e-10, "Newton stops when the largest update of psi is below this (thermal voltages, > 0)");
  e.sublist("newton").set("max_iterations", 20, "Newton steps before the solve is called a failure (>= 1)");
  p.sublist("solver").set("potential", systemSolverDefaults("GMRES", 50), "the potential's Newton systems: solver, preconditioner, Belos, MueLu");
}

enum class UnitSystem { Thermal, SI };
inline const Choices<UnitSystem>& unitSystems() {
  static const Choices<UnitSystem> c{{"thermal", UnitSystem::Thermal}, {"si", UnitSystem::SI}};
  return c;
}

/// units: si: the Debye length lambda_D = sqrt(eps k_B T / (2 z^2 e^2 N_A c)), the thermal voltage
/// k_B T / z e and the permittivity eps_r eps_0 from the electrolyte's keys (CODATA 2018 constants).
inline void readElectrolyte(const Teuchos::ParameterList& salt, ElectrokineticSettings& s) {
  constexpr double e = 1.602176634e-19, kB = 1.380649e-23, NA = 6.02214076e23, eps0 = 8.8541878128e-12;
  const double c = salt.get<double>("concentration"), T = salt.get<double>("temperature"), er = salt.get<double>("relative_permittivity");
  const int z = salt.get<int>("valence");
  require(c > 0.0 && std::isfinite(c), "electrokinetics.electrolyte.concentration must be > 0 (mol/m^3), got " + std::to_string(c));
  require(T > 0.0 && std::isfinite(T), "electrokinetics.electrolyte.temperature must be > 0 (K)");
  require(z >= 1 && z <= 4, "electrokinetics.electrolyte.valence must be 1 ... 4");
  require(er > 0.0 && std::isfinite(er), "electrokinetics.electrolyte.relative_permittivity must be > 0");
  s.permittivity = er * eps0;
  s.thermal_voltage = kB * T / (z * e);
  s.pb.debye_length = std::sqrt(s.permittivity * kB * T / (2.0 * z * z * e * e * NA * c));
  s.si = true;
}

enum class ZetaPattern { None, Cosine, Square };
inline const Choices<ZetaPattern>& zetaPatterns() {
  static const Choices<ZetaPattern> c{{"none", ZetaPattern::None}, {"cosine", ZetaPattern::Cosine}, {"square", ZetaPattern::Square}};
  return c;
}

/// electrokinetics.zeta.pattern and its amplitude (times to_thermal: in thermal voltages), wavelength and the upper wall's shift.
inline void readZetaPattern(const Teuchos::ParameterList& z, bool charged, double to_thermal, ElectrokineticSettings& s) {
  ZetaPattern pattern = ZetaPattern::None;
  try {
    pattern = choose("electrokinetics.zeta.pattern", z.get<std::string>("pattern"), zetaPatterns());
  } catch (const std::invalid_argument& x) {
    throw DeckError(x.what());
  }
  if (pattern == ZetaPattern::None) return;
  require(!charged, "electrokinetics.zeta.pattern is for walls: zeta (a charge pattern is not supported)");
  const double amplitude = z.get<double>("amplitude") * to_thermal, wavelength = z.get<double>("wavelength"), shift = z.get<double>("upper_shift");
  require(std::isfinite(amplitude) && std::abs(amplitude) <= 40.0, "electrokinetics.zeta.amplitude must be finite, |amplitude| <= 40 thermal voltages");
  require(wavelength > 0.0 && std::isfinite(wavelength), "electrokinetics.zeta.wavelength must be > 0 (length)");
  require(std::isfinite(shift), "electrokinetics.zeta.upper_shift must be finite (wavelengths)");
  s.wall.amplitude = {{amplitude, amplitude}};
  s.wall.wavenumber = 2.0 * M_PI / wavelength;
  s.wall.phase = {{0.0, -2.0 * M_PI * shift}};
  s.wall.square = pattern == ZetaPattern::Square;
  s.wavelength = wavelength;
}

/// electrokinetics.zeta.patches: each {wall, from, to, zeta} (zeta times to_thermal), within
/// [0, length] along the wall (DeckError naming the patch's key otherwise).
inline void readZetaPatches(const Teuchos::ParameterList& list, double to_thermal, double length, ElectrokineticSettings& s) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string where = "electrokinetics.zeta.patches." + list.name(it);
    require(list.entry(it).isList(), "key '" + where + "' expects a map {wall: lower|upper, from, to, zeta}");
    const auto& l = Teuchos::getValue<Teuchos::ParameterList>(list.entry(it));
    Detail::checkKeys(l, where, {"wall", "from", "to", "zeta"});
    require(l.isType<std::string>("wall") && (l.get<std::string>("wall") == "lower" || l.get<std::string>("wall") == "upper"),
            "key '" + where + ".wall' must be lower or upper");
    WallPotential& w = s.wall;
    require(w.patches < WallPotential::max_patches, "electrokinetics.zeta.patches: at most " + std::to_string(WallPotential::max_patches) + " patches");
    const double from = Detail::number(l, "from", where), to = Detail::number(l, "to", where), zeta = Detail::number(l, "zeta", where) * to_thermal;
    require(from >= 0.0 && to <= length * (1.0 + 1e-12) && from < to, "key '" + where + "': the patch [" + std::to_string(from) + ", " + std::to_string(to) +
                                                                          ") lies outside the wall [0, " + std::to_string(length) +
                                                                          "] along x or is empty (from < to within the periodic length)");
    require(std::abs(zeta) <= 40.0, "key '" + where + ".zeta' must be |zeta| <= 40 thermal voltages");
    const int k = w.patches++;
    w.side[k] = l.get<std::string>("wall") == "upper" ? 1 : 0;
    w.from[k] = from;
    w.to[k] = to;
    w.value[k] = zeta;
  }
  s.wall.length = length;
}

/// A patterned wall's wavelength must tile the periodic length `length`, and its patches lie
/// on the wall (DeckError otherwise).
inline void requirePatternFits(const Teuchos::ParameterList& d, ElectrokineticSettings& s, double length) {
  const auto& z = d.sublist("electrokinetics").sublist("zeta");
  if (z.isSublist("patches") && z.sublist("patches").numParams() > 0) {
    require(s.pb.walls == ScalarWall::Dirichlet, "electrokinetics.zeta.patches are for walls: zeta");
    readZetaPatches(z.sublist("patches"), s.si ? 1.0 / s.thermal_voltage : 1.0, length, s);
  }
  if (s.wavelength <= 0.0) return;
  const double m = length / s.wavelength;
  require(std::abs(m - std::round(m)) < 1e-9 * std::max(1.0, m) && std::round(m) >= 1,
          "electrokinetics.zeta.wavelength " + std::to_string(s.wavelength) + " must divide the periodic length " + std::to_string(length) +
              " (the pattern would jump at the periodic boundary): a whole number of wavelengths, at least one");
}

inline ElectrokineticSettings readElectrokinetics(const Teuchos::ParameterList& d) {
  const auto& e = d.sublist("electrokinetics");
  ElectrokineticSettings s;
  bool charged = false, si = false;
  try {
    si = choose("electrokinetics.units", e.get<std::string>("units"), unitSystems()) == UnitSystem::SI;
    charged = choose("electrokinetics.walls", e.get<std::string>("walls"), wallCharges()) == WallCharge::Charge;
    s.pb.linear = choose("electrokinetics.model", e.get<std::string>("model"), pbModels()) == PbModelKind::DebyeHuckel;
    s.solver = d.sublist("solver").sublist("potential");
    systemSettings("potential", s.solver);  // the check the solver makes
  } catch (const std::invalid_argument& x) {
    throw DeckError(x.what());
  }
  if (si) {
    readElectrolyte(e.sublist("electrolyte"), s);
  } else {
    s.pb.debye_length = e.get<double>("debye_length");
    require(s.pb.debye_length > 0.0 && std::isfinite(s.pb.debye_length), "electrokinetics.debye_length must be > 0 (length)");
  }
  for (int side = 0; side < 2; ++side) {
    const char* name = side ? "upper" : "lower";
    // si: volts and C/m^2 to thermal voltages and units of eps k_B T / (z e lambda_D)
    const double to_thermal = si ? 1.0 / s.thermal_voltage : 1.0, to_charge = si ? s.pb.debye_length / (s.permittivity * s.thermal_voltage) : 1.0;
    const double zeta = (e.sublist("zeta").isParameter(name) ? e.sublist("zeta").get<double>(name) : 0.0) * to_thermal;
    const double charge = (e.sublist("charge").isParameter(name) ? e.sublist("charge").get<double>(name) : 0.0) * to_charge;
    require(std::isfinite(zeta) && std::abs(zeta) <= 40.0,
            std::string("electrokinetics.zeta.") + name + " must be finite, |zeta| <= 40 thermal voltages (1 V at room temperature)");
    require(std::isfinite(charge) && std::abs(charge) <= 1e6, std::string("electrokinetics.charge.") + name + " must be finite, |sigma| <= 1e6");
    s.charge[side] = charged ? charge : 2.0 * std::sinh(0.5 * zeta);
    s.zeta[side] = charged ? 2.0 * std::asinh(0.5 * charge) : zeta;
    s.wall.base[side] = charged ? -charge / s.pb.debye_length : zeta;
  }
  s.pb.walls = charged ? ScalarWall::Neumann : ScalarWall::Dirichlet;
  readZetaPattern(e.sublist("zeta"), charged, si ? 1.0 / s.thermal_voltage : 1.0, s);
  s.pb.newton_tolerance = e.sublist("newton").get<double>("tolerance");
  s.pb.newton_max_iterations = e.sublist("newton").get<int>("max_iterations");
  require(s.pb.newton_tolerance > 0.0, "electrokinetics.newton.tolerance must be > 0 (thermal voltages)");
  require(s.pb.newton_max_iterations >= 1, "electrokinetics.newton.max_iterations must be >= 1");
  return s;
}

/// The applied field and the electrolyte's constants (flow scenes).
inline void electroosmosisParameters(Teuchos::ParameterList& p, double field_x) {
  Teuchos::ParameterList& e = p.sublist("electrokinetics");
  e.sublist("field").set("x", field_x, "applied electric field E along x (potential units per length, uniform; units: si: V/m)");
  e.sublist("field").set("y", 0.0, "applied electric field E along y");
  e.set("permittivity", 1.0, "units: thermal: permittivity eps of the electrolyte (> 0; the Helmholtz-Smoluchowski velocity is -eps zeta E / mu)");
  e.set("thermal_voltage", 1.0, "units: thermal: k_B T / z e in the deck's potential units (> 0; 1: potentials in thermal voltages)");
}

inline void readElectroosmosis(const Teuchos::ParameterList& d, ElectrokineticSettings& s) {
  const auto& e = d.sublist("electrokinetics");
  s.field[0] = e.sublist("field").get<double>("x");
  s.field[1] = e.sublist("field").get<double>("y");
  if (!s.si) {  // si: from the electrolyte
    s.permittivity = e.get<double>("permittivity");
    s.thermal_voltage = e.get<double>("thermal_voltage");
  }
  require(std::isfinite(s.field[0]) && std::isfinite(s.field[1]), "electrokinetics.field.x and .y must be finite");
  require(s.permittivity > 0.0 && std::isfinite(s.permittivity), "electrokinetics.permittivity must be > 0");
  require(s.thermal_voltage > 0.0 && std::isfinite(s.thermal_voltage), "electrokinetics.thermal_voltage must be > 0");
}

/// A passive species (src/PassiveSpecies.hpp): two streams meeting across y (species.*, solver.species).
inline void speciesParameters(Teuchos::ParameterList& p, double diffusivity) {
  Teuchos::ParameterList& c = p.sublist("species");
  c.set("diffusivity", diffusivity, "diffusivity D of the passive species (length^2/time, > 0)");
  c.set("interface", 0.5, "the two streams (c = 0 below, 1 above) meet at this height, in channel widths (0 to 1)");
  c.set("interface_width", 2.0, "over this width (tanh profile), in spacings (> 0)");
  p.sublist("solver").set("species", systemSolverDefaults("GMRES", 30), "the species' advection-diffusion systems: solver, preconditioner, Belos, MueLu");
}

inline SpeciesSettings readSpecies(const Teuchos::ParameterList& d, const FlowSettings& s, double width, double dx) {
  const auto& c = d.sublist("species");
  SpeciesSettings sp;
  sp.diffusivity = c.get<double>("diffusivity");
  sp.interface = c.get<double>("interface") * width;
  sp.width = c.get<double>("interface_width") * dx;
  require(sp.diffusivity > 0.0 && std::isfinite(sp.diffusivity), "species.diffusivity must be > 0 (length^2/time)");
  require(c.get<double>("interface") > 0.0 && c.get<double>("interface") < 1.0, "species.interface must be in (0, 1) channel widths");
  require(sp.width > 0.0 && std::isfinite(sp.width), "species.interface_width must be > 0 spacings");
  require(s.motion == Motion::Fixed, "species: a passive species needs particles.move: fixed (the Eulerian form; its concentration does not yet travel "
                                     "with moving particles between ranks)");
  sp.theta = s.theta;
  sp.time_end = s.time_end;
  sp.solver = d.sublist("solver").sublist("species");
  try {
    systemSettings("species", sp.solver);
  } catch (const std::invalid_argument& x) {
    throw DeckError(x.what());
  }
  return sp;
}

}  // namespace Isph
