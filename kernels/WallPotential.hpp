// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The zeta potential of a channel's two walls along x (units of k_B T / z e): each wall
/// (the lower, normal +y; the upper, normal -y) has base + amplitude * shape(k x + phase), shape
/// cos (Ajdari's patterned wall) or the square wave sign(cos) (alternating patches), and patches
/// of a value of their own (electrodes, coatings) over it. Written
/// for every boundary particle (owned and ghost: the positions are enough, no halo update).
#include "Types.hpp"

namespace Isph {

struct WallPotential {
  static constexpr int max_patches = 8;
  Kokkos::Array<double, 2> base{{0.0, 0.0}}, amplitude{{0.0, 0.0}}, phase{{0.0, 0.0}};  ///< [lower, upper]
  double wavenumber = 0.0;
  bool square = false;
  /// Patches of their own value on [from, to) of one wall (over base and pattern); x is taken
  /// modulo the periodic length (periodic images of wall particles).
  int patches = 0;
  double length = 0.0;
  Kokkos::Array<double, max_patches> from{}, to{}, value{};
  Kokkos::Array<int, max_patches> side{};
  KOKKOS_INLINE_FUNCTION double at(double x, int s) const {
    const double c = Kokkos::Experimental::cos(wavenumber * x + phase[s]);
    const double shape = square ? (c > 0.0 ? 1.0 : (c < 0.0 ? -1.0 : 0.0)) : c;
    double v = base[s] + amplitude[s] * shape;
    const double xp = length > 0.0 ? x - length * Kokkos::Experimental::floor(x / length) : x;
    for (int k = 0; k < patches; ++k)
      if (side[k] == s && xp >= from[k] && xp < to[k]) v = value[k];
    return v;
  }
};

/// value(j) = the wall potential at boundary particle j (the side from its normal's y component).
template <class ExecSpace, int Dim>
void wallPotential(const ExecSpace& space, int n, const WallPotential& w, const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                   const ConstPointView<Dim, typename ExecSpace::memory_space>& x, const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                   const ScalarView<typename ExecSpace::memory_space>& value) {
  Kokkos::parallel_for(
      "Isph::WallPotential", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int j) { value(j) = kind(j) == 0 ? 0.0 : w.at(x(j, 0), normal(j, 1) > 0.0 ? 0 : 1); });
}

}  // namespace Isph
