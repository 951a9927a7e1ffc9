// SPDX-License-Identifier: BSD-3-Clause
// Every kernel and every View the kernel layer launches or allocates is labelled Isph::..., so
// profiles and the allocation checks of later tests can attribute them (Kokkos Tools callbacks).
#include "Discretization.hpp"
#include <set>
#include <string>

namespace {

std::set<std::string>& kernels() {
  static std::set<std::string> s;
  return s;
}
std::set<std::string>& views() {
  static std::set<std::string> s;
  return s;
}
void onKernel(const char* name, const uint32_t, uint64_t* id) {
  kernels().insert(name);
  *id = 0;
}
/// Ours, or Kokkos' own fill of a View that is ours ("Kokkos::View::initialization [Isph::...]").
bool isIsph(const std::string& k) {
  return k.rfind("Isph::", 0) == 0 || k.find(" [Isph::") != std::string::npos;
}
void onAllocate(Kokkos::Profiling::SpaceHandle, const char* label, const void*, const uint64_t) {
  views().insert(label);
}

}  // namespace

TEST(Labels, EveryKernelAndViewIsLabelledIsph) {
  namespace KT = Kokkos::Tools::Experimental;
  KT::set_begin_parallel_for_callback(onKernel);
  KT::set_begin_parallel_reduce_callback(onKernel);
  KT::set_begin_parallel_scan_callback(onKernel);
  KT::set_allocate_data_callback(onAllocate);
  {
    IsphTest::Discretization<Kokkos::DefaultExecutionSpace, 3> disc(8, 0.3);
    auto f = disc.field([](const std::array<double, 3>& x) { return x[0] * x[1]; });
    disc.gradient(f);
    disc.laplacian(f);
    disc.laplacian(f, false);
    disc.coefficients();
  }
  KT::set_begin_parallel_for_callback(nullptr);
  KT::set_begin_parallel_reduce_callback(nullptr);
  KT::set_begin_parallel_scan_callback(nullptr);
  KT::set_allocate_data_callback(nullptr);
  EXPECT_GE(kernels().size(), 10u);
  for (const auto& k : kernels()) EXPECT_TRUE(isIsph(k)) << "kernel '" << k << "'";
  // Kokkos' own runtime buffers (e.g. Kokkos::Serial::scratch_mem) are not ours to name
  for (const auto& v : views()) EXPECT_TRUE(v.rfind("Isph::", 0) == 0 || v.rfind("Kokkos::", 0) == 0) << "view '" << v << "'";
}
