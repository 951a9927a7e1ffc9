// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief What a run has accumulated besides its particles (iteration statistics, counts, the
/// error history, the output series, phase seconds, restarts), as named lists of numbers. A
/// checkpoint carries it, so a run restarted from one reports what the uninterrupted run would.
/// The values are global (the same on every rank), except phase seconds (rank 0's).
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace Isph {

class RunState {
public:
  void put(const std::string& key, std::vector<double> values) { values_[key] = std::move(values); }
  void put(const std::string& key, double value) { values_[key] = {value}; }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  const std::vector<double>& get(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) throw std::runtime_error("the checkpoint's run state has no '" + key + "'");
    return it->second;
  }
  /// The first value of `key`, or `fallback` when the state does not have it.
  double scalar(const std::string& key, double fallback) const { return has(key) && !get(key).empty() ? get(key)[0] : fallback; }
  bool empty() const { return values_.empty(); }
  const std::map<std::string, std::vector<double>>& entries() const { return values_; }

private:
  std::map<std::string, std::vector<double>> values_;
};

}  // namespace Isph
