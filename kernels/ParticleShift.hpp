// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Particle shifting (Xu, Stansby & Laurence, JCP 228, 2009):
///   dr_i = amplitude * sum_j (rbar_i / |r_ij|)^2 e_ij,  amplitude = C U_max dt,
/// rbar_i the mean neighbour distance: pushes particles away from their closest neighbours,
/// keeping the distribution regular under Lagrangian advection. The sum grows as 1/r^2 for
/// nearly coincident pairs, so each shift is capped at `max_fraction` rbar_i (without the cap a
/// lattice perturbed by half a spacing blew up in one step). Near walls (shiftParticlesAlongWalls)
/// the wall particles push like fluid ones, and a fluid particle with wall neighbours moves only
/// along the wall: the component of its shift along the mean of its wall neighbours' normals is
/// removed, so no shift crosses a wall or piles particles against it. The sum carries no kernel
/// weight that vanishes at the support's edge, so pairs there (within 1e-10 of it) are left out:
/// on a lattice whose spacing divides the support radius (h = 1.5 dx: pairs at 3 dx) they sit
/// exactly on it, and roundoff would count some and not their mirror images (a shift out of a
/// perfect lattice that changed with the units of length).
#include "PairLoop.hpp"

namespace Isph {

namespace Detail {
/// The distance from which a pair no longer counts: the support radius less 1e-10 of it.
KOKKOS_INLINE_FUNCTION double shiftEdge(double support) {
  return support * (1.0 - 1e-10);
}

/// Row i's shift; with Walls, only along the wall its wall neighbours (kind 1) describe.
template <bool Walls, int Dim, class MemSpace, class Kind, class Normals>
KOKKOS_INLINE_FUNCTION void shiftAt(const Neighborhood<Dim, MemSpace>& nb, double amplitude, double max_fraction, double edge, const Kind& kind,
                                    const Normals& normal, int i, double (&s)[Dim]) {
  double mean = 0.0, n[Dim] = {};
  int count = 0;
  nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
    if (rn >= edge) return;
    mean += rn;
    ++count;
    if constexpr (Walls) {
      if (kind(j) == 1)
        for (int d = 0; d < Dim; ++d) n[d] += normal(j, d);
    }
  });
  for (int d = 0; d < Dim; ++d) s[d] = 0.0;
  if (count == 0) return;
  mean /= count;
  nb.forPairs(i, [&](size_t, int, const double(&r)[Dim], double rn) {
    if (rn >= edge) return;
    const double f = mean * mean / (rn * rn) / rn;  // (rbar/r)^2 e, e = r/|r|
    for (int d = 0; d < Dim; ++d) s[d] += f * r[d];
  });
  double len2 = 0.0;
  for (int d = 0; d < Dim; ++d) len2 += amplitude * amplitude * s[d] * s[d];
  const double cap = max_fraction * mean, scale = len2 > cap * cap ? cap / Math::sqrt(len2) : 1.0;
  for (int d = 0; d < Dim; ++d) s[d] *= scale * amplitude;
  double n2 = 0.0, sn = 0.0;
  for (int d = 0; d < Dim; ++d) n2 += n[d] * n[d];
  if (!Walls || !(n2 > 0.0)) return;
  for (int d = 0; d < Dim; ++d) sn += s[d] * n[d];
  for (int d = 0; d < Dim; ++d) s[d] -= sn / n2 * n[d];
}
}  // namespace Detail

/// Pairs at distances up to `support` (the kernel's radius) count.
template <class ExecSpace, int Dim>
void shiftParticles(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, double support, double amplitude,
                    const PointView<Dim, typename ExecSpace::memory_space>& shift, double max_fraction = 0.1) {
  using Mem = typename ExecSpace::memory_space;
  const double edge = Detail::shiftEdge(support);
  Kokkos::parallel_for(
      "Isph::ParticleShift", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim];
        Detail::shiftAt<false, Dim, Mem>(nb, amplitude, max_fraction, edge, 0, 0, i, s);
        for (int d = 0; d < Dim; ++d) shift(i, d) = s[d];
      });
}

/// The rows of nb are fluid particles; kind and normal cover every particle (1: a wall, with its normal).
template <class ExecSpace, int Dim>
void shiftParticlesAlongWalls(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, double support, double amplitude,
                              const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                              const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                              const PointView<Dim, typename ExecSpace::memory_space>& shift, double max_fraction = 0.1) {
  using Mem = typename ExecSpace::memory_space;
  const double edge = Detail::shiftEdge(support);
  Kokkos::parallel_for(
      "Isph::ParticleShift::alongWalls", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double s[Dim];
        Detail::shiftAt<true, Dim, Mem>(nb, amplitude, max_fraction, edge, kind, normal, i, s);
        for (int d = 0; d < Dim; ++d) shift(i, d) = s[d];
      });
}

}  // namespace Isph
