// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Provenance baked in at build time, for every report.
#include "Yaml.hpp"

namespace Isph {
struct BuildInfo {
  static const char* gitHash();
  static const char* compiler();
  static const char* flags();
  static const char* trilinosVersion();
  /// git, compiler, flags, Kokkos backend and threads, Trilinos, MPI ranks.
  static void describe(YamlNode& node, int ranks);
};
}  // namespace Isph
