// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Where a scene's report goes (rank 0): stdout, and with --output DIR the files
/// DIR/report.yaml and the resolved deck DIR/deck.yaml.
#include "Scene.hpp"
#include <src/Deck.hpp>
#include <src/Yaml.hpp>
#include <cstdio>
#include <fstream>
#include <sys/stat.h>

namespace Isph {

inline void publishReport(const RunOptions& options, const YamlNode& report, const Teuchos::ParameterList& deck) {
  const std::string text = report.str();
  std::fputs(text.c_str(), stdout);
  if (!options.output_dir.empty()) {
    ::mkdir(options.output_dir.c_str(), 0755);
    std::ofstream(options.output_dir + "/report.yaml") << text;
    std::ofstream(options.output_dir + "/deck.yaml") << deckToYaml(deck);
  }
}

}  // namespace Isph
