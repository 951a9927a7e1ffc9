// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A field sampled at a point by a kernel-weighted (Shepard) average of the fluid rows:
/// sum_i W(|x_i - x0|) V_i f_i and sum_i W V_i (their ratio is the sample). Also the fluid's
/// volume-weighted sum of one velocity component (a flux) and its volume.
#include "Types.hpp"

namespace Isph {

/// 2D: x0 = (px, py); returns {sum W V u_c, sum W V}.
template <class ExecSpace, class Kernel>
Kokkos::pair<double, double>
probeComponent(const ExecSpace& space, int n, const Kernel& w, double px, double py, int c, const ConstPointView<2, typename ExecSpace::memory_space>& x,
               const ConstPointView<2, typename ExecSpace::memory_space>& u, const ConstScalarView<typename ExecSpace::memory_space>& V,
               const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind) {
  double num = 0.0, den = 0.0;
  Kokkos::parallel_reduce(
      "Isph::KernelProbe::value", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) != 0) return;
        const double r = Math::sqrt((x(i, 0) - px) * (x(i, 0) - px) + (x(i, 1) - py) * (x(i, 1) - py));
        a += w.value(r) * V(i) * u(i, c);
      },
      num);
  Kokkos::parallel_reduce(
      "Isph::KernelProbe::weight", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) != 0) return;
        const double r = Math::sqrt((x(i, 0) - px) * (x(i, 0) - px) + (x(i, 1) - py) * (x(i, 1) - py));
        a += w.value(r) * V(i);
      },
      den);
  return {num, den};
}

/// {sum V u_c, sum V} over the fluid rows.
template <class ExecSpace, int Dim>
Kokkos::pair<double, double> fluidFlux(const ExecSpace& space, int n, int c, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                                       const ConstScalarView<typename ExecSpace::memory_space>& V,
                                       const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind) {
  double flux = 0.0, volume = 0.0;
  Kokkos::parallel_reduce(
      "Isph::KernelProbe::flux", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) == 0) a += V(i) * u(i, c);
      },
      flux);
  Kokkos::parallel_reduce(
      "Isph::KernelProbe::fluidVolume", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) == 0) a += V(i);
      },
      volume);
  return {flux, volume};
}

}  // namespace Isph
