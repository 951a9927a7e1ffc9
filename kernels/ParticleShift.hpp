// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Particle shifting (Xu, Stansby & Laurence, JCP 228, 2009):
///   dr_i = amplitude * sum_j (rbar_i / |r_ij|)^2 e_ij,  amplitude = C U_max dt,
/// rbar_i the mean neighbour distance: pushes particles away from their closest neighbours,
/// keeping the distribution regular under Lagrangian advection. The sum grows as 1/r^2 for
/// nearly coincident pairs, so each shift is capped at `max_fraction` rbar_i (without the cap a
/// lattice perturbed by half a spacing blew up in one step).
#include "PairLoop.hpp"

namespace Isph {

template <class ExecSpace, int Dim>
void shiftParticles(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, double amplitude,
                    const PointView<Dim, typename ExecSpace::memory_space>& shift, double max_fraction = 0.1) {
  Kokkos::parallel_for(
      "Isph::ParticleShift", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double mean = 0.0;
        int count = 0;
        nb.forPairs(i, [&](size_t, int, const double(&)[Dim], double rn) {
          mean += rn;
          ++count;
        });
        double s[Dim] = {};
        if (count > 0) {
          mean /= count;
          nb.forPairs(i, [&](size_t, int, const double(&r)[Dim], double rn) {
            const double f = mean * mean / (rn * rn) / rn;  // (rbar/r)^2 e, e = r/|r|
            for (int d = 0; d < Dim; ++d) s[d] += f * r[d];
          });
        }
        double len2 = 0.0;
        for (int d = 0; d < Dim; ++d) len2 += amplitude * amplitude * s[d] * s[d];
        const double cap = max_fraction * mean, scale = len2 > cap * cap ? cap / Math::sqrt(len2) : 1.0;
        for (int d = 0; d < Dim; ++d) shift(i, d) = scale * amplitude * s[d];
      });
}

}  // namespace Isph
