// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Reference piece for a case without one (e.g. the deck added solids to a validation
/// scene): errors are NaN, and the report says why.
#include "../FlowCase.hpp"
#include <utility>

namespace Isph {

/// No reference (e.g. the deck added solids): errors are NaN; `note` says why.
template <int Dim> class NoReference : public CaseReference<Dim> {
public:
  NoReference(std::string text, std::string note) : text_(std::move(text)), note_(std::move(note)) {}
  std::string describe() const override { return text_; }
  void report(YamlNode& e, MPI_Comm, const Particles<Dim>&, double) const override {
    if (!note_.empty()) e["note"] = note_;
  }

private:
  std::string text_, note_;
};

}  // namespace Isph
