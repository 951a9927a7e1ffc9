// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Deterministic kills for the restart tests: the step named by an environment variable
/// (read once, before the step loop), at which every rank SIGKILLs itself, as a job killed there
/// would be.
#include <csignal>
#include <cstdlib>

namespace Isph {

/// The step in environment variable `name`, or -1.
inline int testKillStep(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : -1;
}

inline void killIf(bool now) {
  if (now) std::raise(SIGKILL);
}

}  // namespace Isph
