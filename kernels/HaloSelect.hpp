// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Selects the points (and periodic images) that lie within a cutoff of a target box:
/// the ghosts a neighbouring subdomain needs, or the periodic images a subdomain needs of itself.
#include "Box.hpp"
#include "CountsToOffsets.hpp"
#include "Types.hpp"

namespace Isph {

/// One selected point: source index and periodic shift code (Box::shiftComponent).
template <class MemSpace> struct HaloSelection {
  Kokkos::View<int*, MemSpace> index;
  Kokkos::View<int*, MemSpace> shift;
  int count = 0;
};

/// Euclidean distance squared from y to the box [lo, hi] (zero inside).
template <int Dim> KOKKOS_INLINE_FUNCTION double distanceToBoxSquared(const double y[Dim], const double lo[Dim], const double hi[Dim]) {
  double d2 = 0.0;
  for (int d = 0; d < Dim; ++d) {
    const double e = y[d] < lo[d] ? lo[d] - y[d] : (y[d] > hi[d] ? y[d] - hi[d] : 0.0);
    d2 += e * e;
  }
  return d2;
}

/// Selects every (i, s), i < n, s an allowed periodic shift, with x_i + s L strictly within
/// `cutoff` of [target_lo, target_hi]. The zero shift is included only if `include_unshifted`
/// (false when the target is the points' own subdomain). Output is ordered by (i, s).
template <class ExecSpace, int Dim>
HaloSelection<typename ExecSpace::memory_space> selectHalo(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x, int n,
                                                           const Box<Dim>& box, const ArrayArg<double, Dim>& target_lo, const ArrayArg<double, Dim>& target_hi,
                                                           double cutoff, bool include_unshifted) {
  using Mem = typename ExecSpace::memory_space;
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const double cut2 = cutoff * cutoff;
  auto selected = KOKKOS_LAMBDA(int i, int s) {
    if (!box.shiftAllowed(s) || (s == Box<Dim>::zeroShift() && !include_unshifted)) return false;
    double y[Dim], lo[Dim], hi[Dim];
    for (int d = 0; d < Dim; ++d) {
      y[d] = box.shifted(x(i, d), s, d);
      lo[d] = target_lo[d];
      hi[d] = target_hi[d];
    }
    return distanceToBoxSquared<Dim>(y, lo, hi) < cut2;
  };
  Kokkos::View<int*, Mem> offset(Kokkos::view_alloc(space, "Isph::HaloSelect::offset"), n + 1);
  Kokkos::parallel_for(
      "Isph::HaloSelect::count", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        int c = 0;
        for (int s = 0; s < Box<Dim>::numShifts(); ++s) c += selected(i, s) ? 1 : 0;
        offset(i) = c;
      });
  const int total = countsToOffsets(space, "Isph::HaloSelect::scan", offset, n);
  HaloSelection<Mem> out;
  out.count = total;
  out.index = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::HaloSelect::index"), total);
  out.shift = Kokkos::View<int*, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::HaloSelect::shift"), total);
  auto index = out.index;
  auto shift = out.shift;
  Kokkos::parallel_for(
      "Isph::HaloSelect::fill", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        int k = offset(i);
        for (int s = 0; s < Box<Dim>::numShifts(); ++s)
          if (selected(i, s)) {
            index(k) = i;
            shift(k) = s;
            ++k;
          }
      });
  return out;
}

}  // namespace Isph
