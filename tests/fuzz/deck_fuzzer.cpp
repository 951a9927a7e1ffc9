// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the deck parser: any byte string, parsed, checked against a list of
// valid keys shaped like the scenes' (nested sublists, every type, free solver sublists), and
// with its "--set k=v" lines applied, must end in a resolved deck or a DeckError: anything else
// (another exception, a crash, a sanitizer report) is a bug.
#include <src/Deck.hpp>
#include <cstddef>
#include <cstdint>
#include <sstream>

namespace {
Teuchos::ParameterList validList() {
  Teuchos::ParameterList p("isph");
  p.set("scene", std::string("taylor_green_2d"), "scene name");
  p.set("resolution", 64, "particles per side");
  p.set("perturbation", 0.0, "spacings");
  p.sublist("kernel").set("name", std::string("wendland_c2"), "kernel");
  p.sublist("kernel").set("h_over_dx", 1.5, "h");
  p.sublist("time").set("end", 0.5, "end");
  p.sublist("time").set("dt", 0.0, "dt");
  p.sublist("benchmark").set("quick", false, "quick");
  p.sublist("solver").sublist("poisson").set("solver", std::string("GMRES"), "solver");
  p.sublist("solver").sublist("poisson").sublist("Belos").set("Convergence Tolerance", 1e-10);
  p.sublist("solver").sublist("poisson").sublist("MueLu").set("verbosity", std::string("none"));
  return p;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Teuchos::ParameterList valid = validList();
  const std::string input(reinterpret_cast<const char*>(data), size);
  // lines "--set k=v" at the end of the input are command-line settings, the rest is the deck
  std::string deck_text, line;
  std::vector<std::string> sets;
  std::istringstream in(input);
  while (std::getline(in, line)) {
    if (line.rfind("--set ", 0) == 0)
      sets.push_back(line.substr(6));
    else
      deck_text += line + "\n";
  }
  try {
    const Teuchos::ParameterList user = Isph::parseDeckText(deck_text, "fuzz");
    Teuchos::ParameterList deck = Isph::resolveDeck(user, valid, {"Belos", "MueLu"});
    for (const auto& s : sets) Isph::applySetting(deck, s, {"Belos", "MueLu"});
    (void)Isph::deckToYaml(deck);
  } catch (const Isph::DeckError&) {
  }
  return 0;
}
