// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Sums over the fluid particles in a slab lo <= x_axis < hi: their number, pressure and
/// velocity along the axis (a cross-section's mean pressure and flow rate, a region's
/// superficial velocity) or along u_axis (a channel core's mean velocity), over rows 0 ... n - 1 of kind 0.
#include "FieldSums.hpp"
#include "Types.hpp"

namespace Isph {

struct SlabSumFields {
  double count = 0.0, p = 0.0, u = 0.0;
};
using SlabSum = FieldSums<SlabSumFields>;
static_assert(sizeof(SlabSum) == 3 * sizeof(double), "a SlabSum is its 3 doubles in a row (one MPI_Allreduce of &count)");

template <class ExecSpace, int Dim>
SlabSum slabSums(const ExecSpace& space, int n, const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                 const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int axis, double lo, double hi,
                 const ConstScalarView<typename ExecSpace::memory_space>& p, const ConstPointView<Dim, typename ExecSpace::memory_space>& u, int u_axis = -1) {
  SlabSum s;
  const int along = u_axis < 0 ? axis : u_axis;
  Kokkos::parallel_reduce(
      "Isph::SlabSums", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, SlabSum& a) {
        if (kind(i) != 0 || x(i, axis) < lo || x(i, axis) >= hi) return;
        a.count += 1.0;
        a.p += p(i);
        a.u += u(i, along);
      },
      Kokkos::Sum<SlabSum>(s));
  return s;
}

}  // namespace Isph
