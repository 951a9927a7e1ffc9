// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Reference pieces with an exact field (references/): the error at the end, optionally
/// the initial state from the field at t = 0, and for transient flows the error's history at
/// t_end / 2^k, k = 5 ... 0 (from the start to steady state).
#include "../FlowCase.hpp"
#include <cmath>
#include <utility>
#include <vector>

namespace Isph {

/// How an exact field is used.
struct ExactUse {
  bool initial_state = false;  ///< the run starts from the field at t = 0 (else at rest)
  bool steady = false;         ///< compared with the field's steady state (t = infinity)
  double history_end = 0.0;    ///< > 0: sample the error at history_end / 2^k, k = 5 ... 0
};

template <int Dim, class Field> class ExactReference : public CaseReference<Dim> {
public:
  ExactReference(const Field& field, ExactUse use, std::string text) : field_(field), use_(use), text_(std::move(text)) {}

  std::string describe() const override { return text_; }
  void initialize(Particles<Dim>& P) const override {
    if (use_.initial_state) setFromReference(ExecSpace(), P.n_owned, field_, 0.0, ConstPointView<Dim, MemSpace>(P.x), P.u, P.p);
  }
  FlowErrors errors(MPI_Comm comm, const Particles<Dim>& P, double t) const override { return flowErrors(comm, P, field_, use_.steady ? 1e30 : t); }
  void observe(MPI_Comm comm, const Particles<Dim>& P, double t) override {
    if (use_.history_end <= 0.0) return;
    while (next_sample_ <= 5) {
      const double ts = use_.history_end / std::pow(2.0, 5 - next_sample_);
      if (t < ts * (1.0 - 1e-9)) break;
      history_.emplace_back(t, errors(comm, P, t).velocity_rms_relative);
      ++next_sample_;
    }
  }
  void report(YamlNode& e, MPI_Comm, const Particles<Dim>&, double) const override {
    for (std::size_t k = 0; k < history_.size(); ++k) {
      YamlNode& h = e["history"][std::to_string(k)];
      h["t"] = history_[k].first;
      h["velocity_rms_relative"] = history_[k].second;
    }
    if (!history_.empty()) {
      double worst = 0.0;
      for (const auto& h : history_) worst = std::max(worst, h.second);
      e["history_max_velocity_rms_relative"] = worst;
    }
  }

  void save(RunState& r) const override {
    std::vector<double> h;
    for (const auto& [t, e] : history_) h.insert(h.end(), {t, e});
    r.put("reference.history", h);
    r.put("reference.next_sample", next_sample_);
  }
  void restore(const RunState& r) override {
    if (!r.has("reference.history")) return;
    const auto& h = r.get("reference.history");
    history_.clear();
    for (std::size_t k = 0; k + 1 < h.size(); k += 2) history_.emplace_back(h[k], h[k + 1]);
    next_sample_ = static_cast<int>(r.scalar("reference.next_sample", 0));
  }

private:
  Field field_;
  ExactUse use_;
  std::string text_;
  int next_sample_ = 0;
  std::vector<std::pair<double, double>> history_;
};

}  // namespace Isph
