// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A small ordered YAML tree for reports: maps keep insertion order, scalars are typed.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Isph {

class YamlNode {
public:
  /// The child `key` of this map, created (in order) if new.
  YamlNode& operator[](const std::string& key) {
    for (auto& kv : children_)
      if (kv.first == key) return *kv.second;
    children_.emplace_back(key, std::make_unique<YamlNode>());
    return *children_.back().second;
  }
  YamlNode& operator=(const std::string& v) { return scalar(quote(v)); }
  YamlNode& operator=(const char* v) { return scalar(quote(v)); }
  YamlNode& operator=(bool v) { return scalar(v ? "true" : "false"); }
  YamlNode& operator=(int v) { return scalar(std::to_string(v)); }
  YamlNode& operator=(long v) { return scalar(std::to_string(v)); }
  YamlNode& operator=(long long v) { return scalar(std::to_string(v)); }
  YamlNode& operator=(unsigned long v) { return scalar(std::to_string(v)); }
  YamlNode& operator=(double v) {
    if (std::isnan(v)) return scalar(".nan");
    if (std::isinf(v)) return scalar(v > 0 ? ".inf" : "-.inf");
    char b[32];
    std::snprintf(b, sizeof b, "%.12g", v);
    return scalar(b);
  }
  /// A flow-style list of numbers: [1.5, 2e-10].
  YamlNode& operator=(const std::vector<double>& items) {
    std::string s = "[";
    for (std::size_t k = 0; k < items.size(); ++k) {
      YamlNode one;
      one = items[k];
      s += (k ? ", " : "") + one.value_;
    }
    return scalar(s + "]");
  }
  /// A flow-style list of strings: [a, b, c].
  YamlNode& list(const std::vector<std::string>& items) {
    std::string s = "[";
    for (std::size_t k = 0; k < items.size(); ++k) s += (k ? ", " : "") + quote(items[k]);
    return scalar(s + "]");
  }

  std::string str(int indent = 0) const {
    std::string out;
    for (const auto& kv : children_) {
      out += std::string(indent, ' ') + kv.first + ":";
      if (kv.second->children_.empty())
        out += " " + (kv.second->value_.empty() ? std::string("{}") : kv.second->value_) + "\n";
      else
        out += "\n" + kv.second->str(indent + 2);
    }
    return out;
  }

private:
  YamlNode& scalar(std::string v) {
    value_ = std::move(v);
    return *this;
  }
  static std::string quote(const std::string& v) {
    const bool plain = !v.empty() && v.find_first_of(":#{}[],&*!|>'\"%@`\n") == std::string::npos && v.front() != ' ' && v.back() != ' ' && v != "true" &&
                       v != "false" && v != "null";
    if (plain) return v;
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\\\"") : c == '\\' ? std::string("\\\\") : c == '\n' ? std::string("\\n") : std::string(1, c);
    return q + "\"";
  }
  std::string value_;
  std::vector<std::pair<std::string, std::unique_ptr<YamlNode>>> children_;
};

}  // namespace Isph
