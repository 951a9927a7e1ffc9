// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A transported scalar c (a passive species) by the theta scheme on rows A (A c = D lap c
/// - u . grad c with the walls folded in, kernels/ScalarWallRows.hpp):
///   (I - theta dt A) c^{n+1} = c^n + (1 - theta) dt A c^n,
/// the matrix written on the pattern and the right-hand side in one pass; boundary rows are the
/// identity (c keeps its value). And the volume-weighted sums a mixing index is made of.
#include "FieldSums.hpp"
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim>
void scalarThetaSystem(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, double implicit_dt,
                       double explicit_dt, const Kokkos::View<const size_t*, typename ExecSpace::memory_space>& diag,
                       const ConstScalarView<typename ExecSpace::memory_space>& rows, const ConstScalarView<typename ExecSpace::memory_space>& c,
                       const ScalarView<typename ExecSpace::memory_space>& values, const MultiColumnView<typename ExecSpace::memory_space>& rhs) {
  Kokkos::parallel_for(
      "Isph::ScalarThetaSystem", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        const bool fluid = i < n_fluid;
        double ac = 0.0;
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
          ac += fluid ? rows(k) * c(nb.index(k)) : 0.0;
          values(k) = fluid ? -implicit_dt * rows(k) : 0.0;
        }
        values(diag(i)) += 1.0;
        rhs(i, 0) = c(i) + (fluid ? explicit_dt * ac : 0.0);
      });
}

struct MixingFields {
  double volume = 0, vc = 0, vc2 = 0;
};
using MixingSums = FieldSums<MixingFields>;

/// sum V, sum V c, sum V c^2 over the fluid rows 0 ... n_fluid - 1.
template <class ExecSpace>
MixingSums mixingSums(const ExecSpace& space, int n_fluid, const ConstScalarView<typename ExecSpace::memory_space>& volume,
                      const ConstScalarView<typename ExecSpace::memory_space>& c) {
  MixingSums out;
  Kokkos::parallel_reduce(
      "Isph::MixingSums", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid),
      KOKKOS_LAMBDA(int i, MixingSums& a) {
        a.volume += volume(i);
        a.vc += volume(i) * c(i);
        a.vc2 += volume(i) * c(i) * c(i);
      },
      Kokkos::Sum<MixingSums>(out));
  return out;
}

/// c = (1 + tanh((x_axis - at) / width)) / 2 on rows 0 ... n - 1: two streams, 0 below and 1 above.
template <class ExecSpace, int Dim>
void twoStreams(const ExecSpace& space, int n, int axis, double at, double width, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                const ScalarView<typename ExecSpace::memory_space>& c) {
  Kokkos::parallel_for(
      "Isph::TwoStreams", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i) { c(i) = 0.5 * (1.0 + Kokkos::Experimental::tanh((x(i, axis) - at) / width)); });
}

}  // namespace Isph
