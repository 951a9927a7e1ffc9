// SPDX-License-Identifier: BSD-3-Clause
#include "Scene.hpp"

namespace Isph {

std::unique_ptr<Scene> makeOperatorsScene();

const std::map<std::string, SceneFactory>& sceneRegistry() {
  static const std::map<std::string, SceneFactory> registry{
      {"operators", makeOperatorsScene},
  };
  return registry;
}

} // namespace Isph
