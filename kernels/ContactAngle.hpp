// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Two fluids at a wall: the colour the walls show the interface, and the contact angle.
///
/// - wallColour: c~ over the fluid neighbours only (Shepard), on every row: on a wall row it is
///   the fluid's colour carried onto the wall (what the interface sees there: no wall colour of
///   its own, so a droplet resting on a wall has no interface along its base); `own` is the
///   particles' colour with the walls' replaced by that extension (the force's sharp colour).
/// - imposeContactAngle (Brackbill et al. 1992, the wall condition on the normal): a fluid
///   particle with wall neighbours and an interface normal n^ = grad c~ / |grad c~| (pointing
///   into the second fluid) gets the normal the contact angle theta asks for,
///     -n^ = cos(theta) n_w + sin(theta) t,
///   n_w the unit mean of its wall neighbours' normals (into the fluid), t the unit tangent along
///   the wall in the direction -n^ already leans (away from the second fluid). theta is measured
///   through the second fluid: 90 degrees is a neutral wall, smaller ones are wetted by it. The
///   curvature then taken from these normals pulls the contact line towards theta.
#include "PairLoop.hpp"

namespace Isph {

/// smooth: c~ over fluid neighbours (kind 0) on rows 0 ... nb.n_rows - 1 (a row with no fluid in
/// reach keeps its own colour); own: colour on fluid rows, smooth on wall rows.
template <class ExecSpace, int Dim, class Kernel>
void wallColour(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& volume,
                const ConstScalarView<typename ExecSpace::memory_space>& colour, const ScalarView<typename ExecSpace::memory_space>& smooth,
                const ScalarView<typename ExecSpace::memory_space>& own) {
  Kokkos::parallel_for(
      "Isph::ContactAngle::wallColour", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        const double w0 = kind(i) == 0 ? w.value(0.0) * volume(i) : 0.0;
        double num = colour(i) * w0, den = w0;
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
          if (kind(j) != 0) return;
          const double wv = w.value(rn) * volume(j);
          num += colour(j) * wv;
          den += wv;
        });
        smooth(i) = den > 0.0 ? num / den : colour(i);
        own(i) = kind(i) == 0 ? colour(i) : smooth(i);
      });
}

/// unit (rows 0 ... n_fluid - 1 of nb): the contact angle's normal where a row has both wall
/// neighbours (kind 1, `normal` their unit normals into the fluid) and an interface normal.
template <class ExecSpace, int Dim>
void imposeContactAngle(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, double cos_theta, double sin_theta,
                        const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                        const ConstPointView<Dim, typename ExecSpace::memory_space>& normal, const PointView<Dim, typename ExecSpace::memory_space>& unit) {
  Kokkos::parallel_for(
      "Isph::ContactAngle::impose", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid), KOKKOS_LAMBDA(int i) {
        double m[Dim], nw[Dim] = {}, m2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          m[d] = -unit(i, d);  // out of the second fluid
          m2 += m[d] * m[d];
        }
        if (!(m2 > 0.0)) return;
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double) {
          if (kind(j) == 1)
            for (int d = 0; d < Dim; ++d) nw[d] += normal(j, d);
        });
        double w2 = 0.0;
        for (int d = 0; d < Dim; ++d) w2 += nw[d] * nw[d];
        if (!(w2 > 0.0)) return;
        const double wl = Math::sqrt(w2);
        double mn = 0.0;
        for (int d = 0; d < Dim; ++d) {
          nw[d] /= wl;
          mn += m[d] * nw[d];
        }
        double t[Dim], t2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          t[d] = m[d] - mn * nw[d];
          t2 += t[d] * t[d];
        }
        if (!(t2 > 1e-12)) return;  // the interface parallel to the wall: no direction along it to turn to
        const double tl = Math::sqrt(t2);
        for (int d = 0; d < Dim; ++d) unit(i, d) = -(cos_theta * nw[d] + sin_theta * t[d] / tl);
      });
}

}  // namespace Isph
