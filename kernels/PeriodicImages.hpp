// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Periodic images of a point set within a cutoff of its own box, appended after the
/// points, so that neighbour search and operators never need a minimum-image rule. Requires
/// every periodic length >= 2 cutoff (then no pair sees two images of the same point).
#include "HaloSelect.hpp"

namespace Isph {

template <int Dim, class MemSpace> struct WithImages {
  PointView<Dim, MemSpace> x;           ///< the n points, then their images
  Kokkos::View<int*, MemSpace> source;  ///< for image k (index n + k): the point it copies
  int n = 0;                            ///< points that are not images
  int numImages() const { return static_cast<int>(source.extent(0)); }
};

template <class ExecSpace, int Dim>
WithImages<Dim, typename ExecSpace::memory_space> appendPeriodicImages(const ExecSpace& space, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                                                       int n, const Box<Dim>& box, double cutoff) {
  using Mem = typename ExecSpace::memory_space;
  Kokkos::Array<double, Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = box.lo[d];
    hi[d] = box.hi[d];
  }
  const auto sel = selectHalo(space, x, n, box, lo, hi, cutoff, false);
  WithImages<Dim, Mem> out;
  out.n = n;
  out.source = sel.index;
  out.x = PointView<Dim, Mem>(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::PeriodicImages::x"), n + sel.count);
  auto y = out.x;
  const auto index = sel.index;
  const auto shift = sel.shift;
  Kokkos::parallel_for(
      "Isph::PeriodicImages::copy", Kokkos::RangePolicy<ExecSpace>(space, 0, n + sel.count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) y(i, d) = i < n ? x(i, d) : box.shifted(x(index(i - n), d), shift(i - n), d);
      });
  return out;
}

/// Copies a per-point scalar from the points to their images (a one-rank halo update).
template <class ExecSpace, class Mem> void copyToImages(const ExecSpace& space, const Kokkos::View<int*, Mem>& source, int n, const ScalarView<Mem>& f) {
  Kokkos::parallel_for(
      "Isph::PeriodicImages::copyField", Kokkos::RangePolicy<ExecSpace>(space, 0, source.extent(0)), KOKKOS_LAMBDA(int k) { f(n + k) = f(source(k)); });
}

}  // namespace Isph
