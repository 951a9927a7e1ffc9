// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A velocity field against an exact one (`flow.velocity(x, t, u)`) over the fluid rows in
/// a band lo <= x_axis < hi: the squared error and the exact field squared, of the whole vector
/// and of one component apart (e.g. the wall-normal velocity of recirculating cells, which
/// carries their stream function).
#include "FieldSums.hpp"
#include "Types.hpp"

namespace Isph {

struct BandErrorFields {
  double du2 = 0, u2 = 0, dc2 = 0, c2 = 0, count = 0;
};
using BandErrorSums = FieldSums<BandErrorFields>;

template <class ExecSpace, int Dim, class Flow>
BandErrorSums bandErrorSums(const ExecSpace& space, int n, const Flow& flow, double t, const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                            const ConstPointView<Dim, typename ExecSpace::memory_space>& x, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                            int axis, double lo, double hi, int component) {
  BandErrorSums out;
  Kokkos::parallel_reduce(
      "Isph::BandErrorSums", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, BandErrorSums& a) {
        if (kind(i) != 0 || x(i, axis) < lo || x(i, axis) >= hi) return;
        double xi[Dim], ue[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        flow.velocity(xi, t, ue);
        for (int d = 0; d < Dim; ++d) {
          const double e = u(i, d) - ue[d];
          a.du2 += e * e;
          a.u2 += ue[d] * ue[d];
          if (d == component) a.dc2 += e * e, a.c2 += ue[d] * ue[d];
        }
        a.count += 1.0;
      },
      Kokkos::Sum<BandErrorSums>(out));
  return out;
}

}  // namespace Isph
