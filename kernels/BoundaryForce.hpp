// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The continuous boundary force of Pan, Bao & Tartakovsky (JCP 259, 2014) for the Robin
/// condition -du/dn = beta (u - u_w) on slip walls: the velocity sees those walls through the
/// Neumann mirror (f_j = f_i, no flux) and the fluid near them feels the volumetric force
///   f_i = -nu beta_i (u_i - u_w,i) delta_i,  delta_i = 2 |grad c|_i,
/// c the fluid indicator (1 fluid, 0 wall) and grad c its corrected gradient: delta is the
/// smoothed surface delta on the fluid side (half of |grad c|'s integral across the surface lies
/// there, hence the 2). beta_i and u_w,i are the slip walls' values weighted as in grad c.
/// Added to the velocity rows: rows(diag) -= beta delta, known += beta delta u_w (the rows are
/// scaled by nu like the Laplacian's).
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim, class Kernel>
void addBoundaryForce(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                      const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& slip,
                      const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                      const ConstPointView<Dim, typename ExecSpace::memory_space>& u_wall, const ScalarView<typename ExecSpace::memory_space>& rows,
                      const PointView<Dim, typename ExecSpace::memory_space>& known) {
  Kokkos::parallel_for(
      "Isph::BoundaryForce", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim] = {}, weight = 0.0, beta = 0.0, uw[Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          if (kind(j) == 0 || slip(j) < 0.0) return;
          const double c = -w.derivativeOverR(rn) * volume(j);  // (c_j - c_i) = -1 for a wall neighbour
          for (int d = 0; d < Dim; ++d) s[d] += c * r[d];
          const double a = Math::abs(w.derivative(rn)) * volume(j);
          weight += a;
          beta += a * slip(j);
          for (int d = 0; d < Dim; ++d) uw[d] += a * u_wall(j, d);
        });
        if (weight == 0.0) return;
        double g2 = 0.0;
        for (int m = 0; m < Dim; ++m) {
          double g = 0.0;
          for (int n = 0; n < Dim; ++n) g += G(i, m, n) * s[n];
          g2 += g * g;
        }
        const double delta = 2.0 * Math::sqrt(g2), b = beta / weight * delta;
        size_t diag = nb.offset(i);
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k)
          if (nb.index(k) == i) diag = k;
        rows(diag) -= b;
        for (int d = 0; d < Dim; ++d) known(i, d) += b * uw[d] / weight;
      });
}

}  // namespace Isph
