// SPDX-License-Identifier: BSD-3-Clause
// A Kokkos Tools library (not linked into isph): time per kernel label, and the live bytes per
// View label at the high-water mark of all Kokkos allocations (isph's, Tpetra's, MueLu's), and
// the allocations made inside the step's phases (Isph::phase::*), by label: count and bytes.
// Printed to stderr at exit. STREAM's buffers (Isph::Stream::*) are left out: they are allocated
// after the step's peak. The allocation figures count what was allocated, not what was touched
// (peak resident memory can be lower).
//   KOKKOS_PROFILE_LIBRARY=build/perf/libisph_kokkos_profile.so isph deck.yaml
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace {
using Clock = std::chrono::steady_clock;

struct Profile {
  std::map<std::string, long long> live, at_peak;                          // bytes by label
  std::unordered_map<const void*, std::pair<std::string, long long>> ptr;  // allocation -> label, bytes
  long long total = 0, peak = 0;
  std::unordered_map<uint64_t, std::pair<std::string, Clock::time_point>> open;
  std::map<std::string, std::pair<double, long>> kernel;  // seconds and calls by label
  uint64_t next_id = 1;
  std::vector<std::string> regions;  // the open profiling regions (isph's phases)
  std::vector<Clock::time_point> region_start;
  std::map<std::string, std::pair<double, long>> region;        // seconds and calls by region path (inclusive)
  std::string last_kernel, peak_where;                          // the last kernel begun; where the peak was
  std::map<std::string, std::pair<long, long long>> in_phases;  // allocations inside a phase region: count, bytes by label

  template <class T> static std::vector<std::pair<T, std::string>> largest(const std::vector<std::pair<T, std::string>>& v, size_t count) {
    auto s = v;
    std::sort(s.rbegin(), s.rend());
    if (s.size() > count) s.resize(count);
    return s;
  }
  ~Profile() {
    std::vector<std::pair<double, std::string>> k;
    double sum = 0.0;
    for (const auto& [name, e] : kernel) {
      k.push_back({e.first, name + " x" + std::to_string(e.second)});
      sum += e.first;
    }
    std::fprintf(stderr, "kokkos_profile: %.3f s in kernels; the longest:\n", sum);
    for (const auto& [t, name] : largest(k, 30)) std::fprintf(stderr, "kokkos_profile: %9.3f s  %s\n", t, name.substr(0, 120).c_str());
    std::vector<std::pair<double, std::string>> r;
    for (const auto& [path, e] : region) r.push_back({e.first, path + " x" + std::to_string(e.second)});
    std::fprintf(stderr, "kokkos_profile: the longest regions (inclusive, by path):\n");
    for (const auto& [t, path] : largest(r, 30)) std::fprintf(stderr, "kokkos_profile: %9.3f s  %s\n", t, path.substr(0, 160).c_str());
    std::vector<std::pair<long long, std::string>> m;
    for (const auto& [name, b] : at_peak)
      if (b > 0) m.push_back({b, name.empty() ? "(no label)" : name});
    std::fprintf(stderr, "kokkos_profile: %.1f MB of Kokkos allocations at their peak (%s); the largest:\n", peak / 1e6, peak_where.c_str());
    for (const auto& [b, name] : largest(m, 25)) std::fprintf(stderr, "kokkos_profile: %9.1f MB  %s\n", b / 1e6, name.c_str());
    std::vector<std::pair<long long, std::string>> a;
    for (const auto& [name, e] : in_phases) a.push_back({e.second, (name.empty() ? "(no label)" : name) + " x" + std::to_string(e.first)});
    std::fprintf(stderr, "kokkos_profile: allocations inside the step's phases (rebuilds included), by label:\n");
    for (const auto& [b, name] : largest(a, 12)) std::fprintf(stderr, "kokkos_profile: %9.3f MB  %s\n", b / 1e6, name.c_str());
  }
};
Profile profile;

void begin(const char* name, uint64_t* id) {
  *id = profile.next_id++;
  profile.last_kernel = name;
  profile.open[*id] = {name, Clock::now()};
}
void end(uint64_t id) {
  const auto it = profile.open.find(id);
  if (it == profile.open.end()) return;
  auto& e = profile.kernel[it->second.first];
  e.first += std::chrono::duration<double>(Clock::now() - it->second.second).count();
  ++e.second;
  profile.open.erase(it);
}
}  // namespace

struct SpaceHandle {
  char name[64];
};

extern "C" {
void kokkosp_init_library(int, uint64_t, uint32_t, void*) {}
void kokkosp_finalize_library() {}
void kokkosp_begin_parallel_for(const char* name, uint32_t, uint64_t* id) {
  begin(name, id);
}
void kokkosp_end_parallel_for(uint64_t id) {
  end(id);
}
void kokkosp_begin_parallel_reduce(const char* name, uint32_t, uint64_t* id) {
  begin(name, id);
}
void kokkosp_end_parallel_reduce(uint64_t id) {
  end(id);
}
void kokkosp_begin_parallel_scan(const char* name, uint32_t, uint64_t* id) {
  begin(name, id);
}
void kokkosp_end_parallel_scan(uint64_t id) {
  end(id);
}
void kokkosp_push_profile_region(const char* name) {
  profile.regions.emplace_back(name);
  profile.region_start.push_back(Clock::now());
}
void kokkosp_pop_profile_region() {
  if (profile.regions.empty()) return;
  std::string path;
  for (const auto& r : profile.regions) path += (path.empty() ? "" : " > ") + r;
  auto& e = profile.region[path];
  e.first += std::chrono::duration<double>(Clock::now() - profile.region_start.back()).count();
  ++e.second;
  profile.regions.pop_back();
  profile.region_start.pop_back();
}
void kokkosp_allocate_data(SpaceHandle, const char* label, const void* ptr, uint64_t size) {
  const std::string name(label);
  if (name.rfind("Isph::Stream", 0) == 0) return;
  profile.live[name] += static_cast<long long>(size);
  profile.ptr[ptr] = {name, static_cast<long long>(size)};
  profile.total += static_cast<long long>(size);
  if (!profile.regions.empty() && profile.regions.front().rfind("Isph::phase::", 0) == 0) {
    auto& e = profile.in_phases[name];
    ++e.first;
    e.second += static_cast<long long>(size);
  }
  if (profile.total > profile.peak) {
    profile.peak = profile.total;
    profile.at_peak = profile.live;
    profile.peak_where = "in ";
    for (const auto& r : profile.regions) profile.peak_where += r + " > ";
    profile.peak_where += "allocating " + name + ", after kernel " + profile.last_kernel;
  }
}
void kokkosp_deallocate_data(SpaceHandle, const char*, const void* ptr, uint64_t) {
  const auto it = profile.ptr.find(ptr);
  if (it == profile.ptr.end()) return;
  profile.live[it->second.first] -= it->second.second;
  profile.total -= it->second.second;
  profile.ptr.erase(it);
}
}
