// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The deck's kernel.name mapped to one concrete kernel type: withKernel() calls
/// f(Tag<Kernel>{}) for the chosen one (the one place the choice is written out).
#include <kernels/WendlandC2.hpp>
#include <kernels/WendlandC4.hpp>

namespace Isph {

enum class KernelType { WendlandC2, WendlandC4 };

template <class Kernel> struct KernelTag { using type = Kernel; };

template <int Dim, class F> decltype(auto) withKernel(KernelType k, F&& f) {
  if (k == KernelType::WendlandC4) return f(KernelTag<WendlandC4<Dim>>{});
  return f(KernelTag<WendlandC2<Dim>>{});
}

}  // namespace Isph
