// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Deterministic kills for the restart tests: when the environment variable `name` holds
/// `step`, every rank SIGKILLs itself at this point (as a job killed there would be).
#include <csignal>
#include <cstdlib>

namespace Isph {

inline void testKillPoint(const char* name, int step) {
  const char* v = std::getenv(name);
  if (v && std::atoi(v) == step) std::raise(SIGKILL);
}

}  // namespace Isph
