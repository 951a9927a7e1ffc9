// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief What a flow scene is, composed from pieces (drivers/pieces/): a geometry (the box and
/// the initial particles: a periodic lattice, or a walled box with solids), a reference (the
/// initial state and the error against an exact field, a table, or nothing) and the physics that
/// drives it (body force, velocity scale). runFlowCase() runs any such case through the
/// projection solver and writes the report; a scene (drivers/flows/) only builds its case.
///
/// The pieces are virtual: their methods run on the host, a few times per step at most, and
/// launch their own kernels; the solver below them is one template instantiation per dimension
/// and kernel (drivers/FlowRun.cpp).
#include "FlowDeck.hpp"
#include "Scene.hpp"
#include <kernels/Box.hpp>
#include <src/Electrokinetics.hpp>
#include <src/FlowDiagnostics.hpp>
#include <src/MultiphaseSettings.hpp>
#include <src/SpeciesSettings.hpp>
#include <src/RunState.hpp>
#include <src/Yaml.hpp>
#include <memory>
#include <optional>
#include <string>

namespace Isph {

/// Where the particles are: the box (with its periodic directions) and the initial lattice.
template <int Dim> class CaseGeometry {
public:
  virtual ~CaseGeometry() = default;
  virtual Box<Dim> box() const = 0;
  /// The lattice spacing dx.
  virtual double spacing() const = 0;
  /// The length scale L of the report (domain_length).
  virtual double length() const = 0;
  /// The initial particles, distributed over comm (collective).
  virtual Particles<Dim> particles(MPI_Comm comm) = 0;
  /// Lattice sites (an upper bound of the particles), before any is made: the memory preflight.
  virtual double sites() const = 0;
  /// Fields of the report's error section (e.g. fluid and wall site counts).
  virtual void report(YamlNode&) const {}
  /// What it has counted, for a checkpoint, and back at a restart.
  virtual void save(RunState&) const {}
  virtual void restore(const RunState&) {}
};

/// What a run is measured against, and what it starts from.
template <int Dim> class CaseReference {
public:
  virtual ~CaseReference() = default;
  /// error.reference: what the errors are against.
  virtual std::string describe() const = 0;
  /// The initial state of the owned particles (default: at rest, p = 0).
  virtual void initialize(Particles<Dim>&) const {}
  /// Errors of the owned fluid particles at time t (collective; NaN without an exact field).
  virtual FlowErrors errors(MPI_Comm, const Particles<Dim>&, double) const { return FlowErrors::none(); }
  /// Called after every healthy step (collective): transient references sample their error.
  virtual void observe(MPI_Comm, const Particles<Dim>&, double) {}
  /// The reference's own fields of the report's error section (collective).
  virtual void report(YamlNode&, MPI_Comm, const Particles<Dim>&, double) const {}
  /// What it has observed (e.g. an error history), for a checkpoint, and back at a restart.
  virtual void save(RunState&) const {}
  virtual void restore(const RunState&) {}
};

/// A decaying flow's energy may never exceed its initial value (and its decay is checked); a
/// driven flow's is bounded by U^2/2 (U the scene's velocity scale).
enum class EnergyKind { Decaying, Driven };

template <int Dim> struct FlowCase {
  std::unique_ptr<CaseGeometry<Dim>> geometry;
  std::unique_ptr<CaseReference<Dim>> reference;
  double speed = 1.0;     ///< velocity scale U: time step from time.cfl, energy bound, shifting amplitude
  double reynolds = 0.0;  ///< reported
  double body_force[3] = {0.0, 0.0, 0.0};
  bool open_boundaries = false;  ///< inflow and outflow particles (the pressure is then fixed at the outflow)
  EnergyKind energy = EnergyKind::Decaying;
  /// Physics pieces besides Navier-Stokes, made for the run's kernel by runFlowCase (src/StepPhysics.hpp):
  /// electro-osmosis (the double layer's potential and the applied field's force on it), a passive species,
  std::optional<ElectrokineticSettings> electrokinetics;
  std::optional<SpeciesSettings> species;
  /// two fluids with surface tension (the reference's initialize() gives the particles their colour)
  std::optional<MultiphaseSettings> multiphase;

  /// The energy the checks.energy_growth bound multiplies, and its name in a failure message.
  double energyScale(double ke_initial) const { return energy == EnergyKind::Decaying ? ke_initial : std::max(ke_initial, 0.5 * speed * speed); }
  std::string energyScaleName() const { return energy == EnergyKind::Decaying ? "its initial value" : "U^2/2 (U the scene's velocity scale)"; }
};

/// Runs the case with the deck's settings (kernel, solvers, output, checkpoints, benchmark) and
/// publishes its report; returns the exit code (0 valid, 1 not). drivers/FlowRun.cpp.
template <int Dim>
int runFlowCase(MPI_Comm comm, const std::string& scene, const FlowSettings& settings, const Teuchos::ParameterList& deck, const RunOptions& options,
                FlowCase<Dim>& flow);

}  // namespace Isph
