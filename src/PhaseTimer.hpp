// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Named, ordered phase timers (fenced, so device work is counted where it is launched),
/// reduced over ranks to min/mean/max for the report. Each timed phase is also a Kokkos
/// profiling region "Isph::phase::<name>", so Kokkos Tools (perf/kokkos_profile.cpp, the
/// space-time stack, nsys) attribute kernels and allocations to the step's phases.
#include <Kokkos_Core.hpp>
#include <mpi.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace Isph {

class PhaseTimer {
public:
  explicit PhaseTimer(std::vector<std::string> phases) : names_(std::move(phases)), seconds_(names_.size(), 0.0) {
    for (const auto& n : names_) regions_.push_back("Isph::phase::" + n);
  }

  class Scope {
  public:
    Scope(PhaseTimer& t, std::size_t k) : t_(t), k_(k), start_(MPI_Wtime()) { Kokkos::Profiling::pushRegion(t_.regions_[k_]); }
    ~Scope() {
      Kokkos::fence();
      t_.seconds_[k_] += MPI_Wtime() - start_;
      Kokkos::Profiling::popRegion();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    PhaseTimer& t_;
    std::size_t k_;
    double start_;
  };

  /// Times the enclosing scope as `phase` (which must be one of the names given).
  Scope time(const std::string& phase) {
    Kokkos::fence();
    return Scope(*this, index(phase));
  }
  double seconds(const std::string& phase) const { return seconds_[index(phase)]; }
  const std::vector<std::string>& names() const { return names_; }
  void reset() { std::fill(seconds_.begin(), seconds_.end(), 0.0); }
  /// This rank's seconds per phase (a checkpoint keeps them), and putting them back.
  const std::vector<double>& allSeconds() const { return seconds_; }
  void setSeconds(const std::vector<double>& s) {
    if (s.size() == seconds_.size()) seconds_ = s;
  }

  struct Stats {
    double min, mean, max;
  };
  /// Per phase, over the ranks of comm (collective).
  std::vector<Stats> reduce(MPI_Comm comm) const {
    const int n = static_cast<int>(seconds_.size());
    std::vector<double> lo(n), hi(n), sum(n);
    int size = 1;
    MPI_Comm_size(comm, &size);
    MPI_Allreduce(seconds_.data(), lo.data(), n, MPI_DOUBLE, MPI_MIN, comm);
    MPI_Allreduce(seconds_.data(), hi.data(), n, MPI_DOUBLE, MPI_MAX, comm);
    MPI_Allreduce(seconds_.data(), sum.data(), n, MPI_DOUBLE, MPI_SUM, comm);
    std::vector<Stats> s(n);
    for (int k = 0; k < n; ++k) s[k] = {lo[k], sum[k] / size, hi[k]};
    return s;
  }

private:
  std::size_t index(const std::string& phase) const {
    for (std::size_t k = 0; k < names_.size(); ++k)
      if (names_[k] == phase) return k;
    throw std::logic_error("PhaseTimer: no phase named " + phase);
  }
  std::vector<std::string> names_, regions_;
  std::vector<double> seconds_;
};

}  // namespace Isph
