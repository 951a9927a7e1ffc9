// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A scalar field against an exact one (`exact.potential(x)`): volume-weighted sums of
/// the squared error and of the exact field squared, and the largest error, over the fluid rows.
#include "FieldSums.hpp"
#include "Types.hpp"

namespace Isph {

struct ScalarErrorFields {
  double de2 = 0, e2 = 0, count = 0;
};
using ScalarErrorSums = FieldSums<ScalarErrorFields>;

/// Sums over rows [0, n_fluid) and (in `largest`) max |f - f_exact|.
template <class ExecSpace, int Dim, class Exact>
ScalarErrorSums scalarErrorSums(const ExecSpace& space, int n_fluid, const Exact& exact, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                const ConstScalarView<typename ExecSpace::memory_space>& f, const ConstScalarView<typename ExecSpace::memory_space>& volume,
                                double& largest) {
  ScalarErrorSums out;
  Kokkos::parallel_reduce(
      "Isph::ScalarError::sums", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid),
      KOKKOS_LAMBDA(int i, ScalarErrorSums& a) {
        double xi[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        const double e = exact.potential(xi), d = f(i) - e;
        a.de2 += volume(i) * d * d;
        a.e2 += volume(i) * e * e;
        a.count += 1.0;
      },
      Kokkos::Sum<ScalarErrorSums>(out));
  largest = 0.0;
  Kokkos::parallel_reduce(
      "Isph::ScalarError::max", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid),
      KOKKOS_LAMBDA(int i, double& mx) {
        double xi[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        mx = Math::max(mx, Math::abs(f(i) - exact.potential(xi)));
      },
      Kokkos::Max<double>(largest));
  return out;
}

}  // namespace Isph
