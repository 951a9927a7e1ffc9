// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Scene decks: YAML read by Teuchos, checked against the scene's list of valid keys
/// (with defaults, types and documentation), then `--set key=value` overrides. Any problem is a
/// DeckError naming the key and what is expected, never a crash or a silent default.
#include <Teuchos_ParameterList.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace Isph {

class DeckError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Reads a deck file into a parameter list (DeckError if missing, unreadable or not YAML).
Teuchos::ParameterList readDeckFile(const std::string& path);
/// Parses deck text (`name` for messages); DeckError if it is empty or not YAML.
Teuchos::ParameterList parseDeckText(const std::string& text, const std::string& name);

/// Checks `user` against `valid` (unknown keys with the closest valid one suggested, types,
/// sublists) and returns the valid list with the user's values in place of the defaults.
/// Sublists of `valid` named in `free_sublists` (e.g. "Belos", "MueLu") are taken as given.
Teuchos::ParameterList resolveDeck(const Teuchos::ParameterList& user, const Teuchos::ParameterList& valid, const std::vector<std::string>& free_sublists = {});

/// Applies "a.b.c=value" to a resolved deck: the key must exist; the value is parsed as the
/// type the key has.
void applySetting(Teuchos::ParameterList& deck, const std::string& assignment, const std::vector<std::string>& free_sublists = {});

/// The deck as YAML (for the resolved copy written beside the output).
std::string deckToYaml(const Teuchos::ParameterList& deck);

/// "key (double, default 1.5): doc" lines for --help.
std::string describeDeck(const Teuchos::ParameterList& valid, const std::string& prefix = "");

/// Closest of `options` to `word` by edit distance ("" if none is close).
std::string closestMatch(const std::string& word, const std::vector<std::string>& options);

}  // namespace Isph
