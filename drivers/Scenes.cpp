// SPDX-License-Identifier: BSD-3-Clause
#include "Scene.hpp"

namespace Isph {

std::unique_ptr<Scene> makeOperatorsScene();
std::unique_ptr<Scene> makeTaylorGreenScene();
std::unique_ptr<Scene> makeAbcScene();
std::unique_ptr<Scene> makeBenchScene();

const std::map<std::string, SceneFactory>& sceneRegistry() {
  static const std::map<std::string, SceneFactory> registry{
      {"operators", makeOperatorsScene},
      {"taylor_green_2d", makeTaylorGreenScene},
      {"abc_3d", makeAbcScene},
      {"bench_3d", makeBenchScene},
  };
  return registry;
}

} // namespace Isph
