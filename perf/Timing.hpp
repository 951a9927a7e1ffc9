// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Wall-clock seconds of repeated calls, fenced, as min / median / max (the benchmarks' timer).
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>
#include <vector>

namespace IsphPerf {

struct Stat {
  double min, median, max;
};
inline Stat stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t.front(), t[t.size() / 2], t.back()};
}

template <class F> Stat timeIt(int repeats, const F& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    Kokkos::fence();
    const auto a = std::chrono::steady_clock::now();
    f();
    Kokkos::fence();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  return stats(t);
}

}  // namespace IsphPerf
