// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Cartesian lattices with a reproducible random perturbation, generated on the device.
/// The perturbation of point i depends only on (seed, i), never on the backend or thread count.
#include "Box.hpp"
#include "Types.hpp"
#include <cstdint>

namespace Isph {

/// splitmix64: a counter-based generator, so every point draws its own numbers in parallel.
KOKKOS_INLINE_FUNCTION std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
/// Uniform in [-1, 1).
KOKKOS_INLINE_FUNCTION double uniformSigned(std::uint64_t seed, std::uint64_t i, int d) {
  const std::uint64_t z = splitmix64(seed * 0x2545f4914f6cdd1dULL + i * 8 + static_cast<std::uint64_t>(d));
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/// Coordinate d of lattice point i (x fastest) of the n[0] x ... x n[Dim-1] cell-centred
/// lattice of the box, moved by a uniform random amount in [-chi, chi] spacings and wrapped
/// back into periodic directions. Depends only on its arguments: any rank can make any point.
template <int Dim>
KOKKOS_INLINE_FUNCTION double latticeCoordinate(const Box<Dim>& box, const ArrayArg<int, Dim>& n, double chi, std::uint64_t seed, long long i, int d) {
  long long rest = i;
  for (int e = 0; e < d; ++e) rest /= n[e];
  const int c = static_cast<int>(rest % n[d]);
  const double dx = box.length(d) / n[d];
  double v = box.lo[d] + (c + 0.5) * dx + chi * dx * uniformSigned(seed, static_cast<std::uint64_t>(i), d);
  if (box.periodic[d]) {
    if (v < box.lo[d]) v += box.length(d);
    if (v >= box.hi[d]) v -= box.length(d);
  }
  return v;
}

/// The whole lattice of latticeCoordinate(), in point order.
template <class ExecSpace, int Dim>
PointView<Dim, typename ExecSpace::memory_space> makeLattice(const ExecSpace& space, const Box<Dim>& box, const ArrayArg<int, Dim>& n, double chi,
                                                             std::uint64_t seed) {
  long long total = 1;
  for (int d = 0; d < Dim; ++d) total *= n[d];
  PointView<Dim, typename ExecSpace::memory_space> x(Kokkos::view_alloc(space, Kokkos::WithoutInitializing, "Isph::Lattice::x"), total);
  Kokkos::parallel_for(
      "Isph::Lattice", Kokkos::RangePolicy<ExecSpace>(space, 0, total), KOKKOS_LAMBDA(long long i) {
        for (int d = 0; d < Dim; ++d) x(i, d) = latticeCoordinate<Dim>(box, n, chi, seed, i, d);
      });
  return x;
}

}  // namespace Isph
