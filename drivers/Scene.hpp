// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief What the isph executable runs: a scene, chosen by the deck's `scene` key. Virtual at
/// this level only; each scene instantiates its templated kernels once for its choices.
#include <Teuchos_ParameterList.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mpi.h>
#include <string>

namespace Isph {

struct RunOptions {
  std::string output_dir;  ///< empty: no files written
  std::string deck_path;
  std::string restart;  ///< checkpoint to resume from (empty: start from the initial state)
};

class Scene {
public:
  virtual ~Scene() = default;
  virtual std::string description() const = 0;
  /// Every key the scene accepts, with its default, type and documentation.
  virtual Teuchos::ParameterList validParameters() const = 0;
  /// Sublists passed to a library as given (not checked key by key).
  virtual std::vector<std::string> freeSublists() const { return {}; }
  /// Runs the resolved deck; returns the process exit code. Throws DeckError on a bad value.
  virtual int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) = 0;
};

using SceneFactory = std::function<std::unique_ptr<Scene>()>;
/// Scene name -> creator, one line per scene in Scenes.cpp.
const std::map<std::string, SceneFactory>& sceneRegistry();

}  // namespace Isph
