// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A flow scene as a table entry: its name, description, keys and how its case is built
/// from them. FlowScene turns an entry into a Scene (the registry's interface): it reads the
/// common keys (drivers/FlowDeck.hpp), checks the step mode, builds the case and runs it.
#include "FlowCase.hpp"
#include <functional>
#include <vector>
#include <memory>

namespace Isph {

template <int Dim> struct FlowSceneSpec {
  FlowSceneSpec(std::string name_, std::string description_, Boundaries boundaries_)
      : name(std::move(name_)), description(std::move(description_)), boundaries(boundaries_) {}
  std::string name, description;
  Boundaries boundaries;
  /// The smallest `resolution` the scene accepts, and what it counts.
  int min_resolution = 8;
  std::string resolution_unit = "particles per side";
  /// Sublists of the scene's own passed as given (checked by the scene), besides the solvers' and the solids.
  std::vector<std::string> free_sublists;
  /// Declares the scene's keys after `scene` (flowParameters() with its defaults, then its own).
  std::function<void(Teuchos::ParameterList&)> keys;
  /// Builds the case from the common settings (which a scene may complete, e.g. a viscosity
  /// from a Reynolds number) and the deck; throws DeckError naming a bad key.
  std::function<FlowCase<Dim>(FlowSettings&, const Teuchos::ParameterList&, MPI_Comm)> build;
};

template <int Dim> class FlowScene : public Scene {
public:
  explicit FlowScene(FlowSceneSpec<Dim> spec) : spec_(std::move(spec)) {}
  std::string description() const override { return spec_.description; }
  std::vector<std::string> freeSublists() const override {
    std::vector<std::string> free{"Belos", "MueLu"};
    if (spec_.boundaries == Boundaries::Walled) free.push_back("solids");
    free.insert(free.end(), spec_.free_sublists.begin(), spec_.free_sublists.end());
    return free;
  }
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList p("isph");
    p.set("scene", spec_.name, "scene name");
    spec_.keys(p);
    return p;
  }
  int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) override {
    FlowSettings s = readFlowSettings(deck);
    require(s.resolution >= spec_.min_resolution,
            "resolution must be at least " + std::to_string(spec_.min_resolution) + " " + spec_.resolution_unit + ", got " + std::to_string(s.resolution));
    const StepMode mode{spec_.boundaries, s.motion, s.theta == 0.0 ? ViscousTerm::Explicit : ViscousTerm::Implicit};
    require(unsupported(mode).empty(), unsupported(mode));
    FlowCase<Dim> c = spec_.build(s, deck, comm);
    StepMode with_pieces = mode;
    with_pieces.two_fluids = c.multiphase.has_value();
    require(unsupported(with_pieces).empty(), unsupported(with_pieces));
    return runFlowCase<Dim>(comm, spec_.name, s, deck, options, c);
  }

private:
  FlowSceneSpec<Dim> spec_;
};

template <int Dim> std::unique_ptr<Scene> makeFlowScene(FlowSceneSpec<Dim> spec) {
  return std::make_unique<FlowScene<Dim>>(std::move(spec));
}

}  // namespace Isph
