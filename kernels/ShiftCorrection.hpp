// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Fields follow a particle shift dr (kernels/ParticleShift.hpp) to first order:
/// phi += dr . grad phi, u_c += dr . grad u_c, gradients taken before the move; then the move.
#include "Types.hpp"

namespace Isph {

template <class ExecSpace, int Dim>
void shiftScalar(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& shift,
                 const ConstPointView<Dim, typename ExecSpace::memory_space>& grad, const ScalarView<typename ExecSpace::memory_space>& f) {
  Kokkos::parallel_for(
      "Isph::ShiftCorrection::scalar", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) f(i) += shift(i, d) * grad(i, d);
      });
}

/// gu(i, d, c) = d_d u_c.
template <class ExecSpace, int Dim>
void shiftVector(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& shift,
                 const ConstTensorView<Dim, typename ExecSpace::memory_space>& gu, const PointView<Dim, typename ExecSpace::memory_space>& u) {
  Kokkos::parallel_for(
      "Isph::ShiftCorrection::vector", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < Dim; ++c)
          for (int d = 0; d < Dim; ++d) u(i, c) += shift(i, d) * gu(i, d, c);
      });
}

template <class ExecSpace, int Dim>
void applyShift(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& shift,
                const PointView<Dim, typename ExecSpace::memory_space>& x, double scale = 1.0) {
  Kokkos::parallel_for(
      "Isph::ShiftCorrection::move", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) x(i, d) += scale * shift(i, d);
      });
}

}  // namespace Isph
