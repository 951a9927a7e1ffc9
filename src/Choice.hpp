// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A deck key with a fixed set of values, declared once as a table of (name, enum value):
/// the table documents the key ("a, b or c") and reads it into the enum, so settings are typed
/// and no string is compared after the deck is read.
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace Isph {

template <class E> using Choices = std::vector<std::pair<std::string, E>>;

/// "a or b", "a, b or c".
template <class E> std::string describeChoices(const Choices<E>& options) {
  std::string s;
  for (std::size_t k = 0; k < options.size(); ++k) s += (k == 0 ? "" : k + 1 == options.size() ? " or " : ", ") + options[k].first;
  return s;
}

/// The enum value named `value`; std::invalid_argument "KEY must be a, b or c, got 'value'".
template <class E> E choose(const std::string& key, const std::string& value, const Choices<E>& options) {
  for (const auto& [name, e] : options)
    if (name == value) return e;
  throw std::invalid_argument(key + " must be " + describeChoices(options) + ", got '" + value + "'");
}

/// The name of an enum value (for reports).
template <class E> std::string choiceName(E e, const Choices<E>& options) {
  for (const auto& [name, v] : options)
    if (v == e) return name;
  return "?";
}

}  // namespace Isph
