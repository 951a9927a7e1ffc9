// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Pairs side by side in a CPU core's vector registers, for the host paths of the pair
/// loops that sum many moments per row (kernels/CorrectionRows.hpp).
///
/// A row's pairs are gathered into a row buffer (structure of arrays, in L1), then summed a
/// few moments at a time over `Lanes::width` pairs at once, each sum in a register. Written
/// with the compilers' vector extensions (GCC, Clang and the compilers built on them), whose
/// width follows the instruction set the build targets: 2 doubles (SSE2, the portable x86-64
/// build), 4 (AVX) or 8 (AVX-512, ISPH_ENABLE_NATIVE on this machine). A summed moment is the
/// sum of its lanes' partial sums: the same terms as a pair-by-pair sum, added in another order
/// (results agree to rounding). Device spaces and other compilers keep one pair per thread.
#include <Kokkos_Core.hpp>
#include <cstring>
#include <type_traits>

#if defined(__GNUC__) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__) && !defined(__SYCL_DEVICE_ONLY__)
#define ISPH_PAIR_LANES 1
#else
#define ISPH_PAIR_LANES 0
#endif

namespace Isph {

/// True for execution spaces whose threads run on the host (Serial, OpenMP, Threads).
template <class ExecSpace> constexpr bool runsOnHost() {
  return std::is_same_v<typename ExecSpace::memory_space, Kokkos::HostSpace>;
}

#if ISPH_PAIR_LANES
struct Lanes {
#if defined(__AVX512F__)
  static constexpr int width = 8;
#elif defined(__AVX__)
  static constexpr int width = 4;
#else
  static constexpr int width = 2;
#endif
  typedef double V __attribute__((vector_size(sizeof(double) * width)));
  /// width doubles from p (any alignment).
  static V load(const double* p) {
    V v;
    std::memcpy(&v, p, sizeof(V));
    return v;
  }
  static double sum(const V& v) {
    double s = 0.0;
    for (int l = 0; l < width; ++l) s += v[l];
    return s;
  }
};
#endif

}  // namespace Isph
