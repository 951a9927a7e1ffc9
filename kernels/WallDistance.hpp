// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Each fluid particle's distance to the wall, for Morris mirroring (docs/METHOD.md §3):
/// - normals: from the wall neighbours' surface points, d_i = min_j n_j . (x_i - x_j) - depth_j
///   (exact at planes; wall particles carry their depth and normal, as a voxel image's distance
///   transform would give them);
/// - holmes: from the one-sided kernel sum psi_i = V_i sum_{j fluid} W_ij (Holmes et al.), mapped to
///   a distance by the kernel's own flat-wall fraction psi(d). The linear map of the reference,
///   d = 2 r_c (psi - 1/2), puts the first lattice layer (d = dx/2) at 1.5 dx with Wendland C2,
///   h = 1.5 dx: the calibrated map gives 0.54 dx.
/// Rows with no wall neighbour get the cutoff (they see no wall).
#include "PairLoop.hpp"
#include <vector>

namespace Isph {

enum class WallDistanceMethod { Normals, Holmes };

/// psi(d) of a flat wall for the kernel, sampled at d = k r_c / (n - 1), k = 0 ... n - 1 (from 1/2 to 1).
template <int Dim, class Kernel> std::vector<double> flatWallFraction(const Kernel& w, int n = 65) {
  const double rc = w.radius();
  const int m = 2000;  // midpoint rule for the marginal m(s) = integral of W over the plane at offset s
  auto marginal = [&](double s) {
    double sum = 0.0;
    const double t_max = Math::sqrt(Math::max(rc * rc - s * s, 0.0)), dt = t_max / m;
    for (int k = 0; k < m; ++k) {
      const double t = (k + 0.5) * dt, r = Math::sqrt(s * s + t * t);
      sum += (Dim == 2 ? 2.0 : 2.0 * M_PI * t) * w.value(r) * dt;
    }
    return sum;
  };
  std::vector<double> cum(m + 1, 0.0);  // integral of m from 0 to s, on a fine grid
  const double ds = rc / m;
  for (int k = 0; k < m; ++k) cum[k + 1] = cum[k] + marginal((k + 0.5) * ds) * ds;
  std::vector<double> psi(n);
  for (int k = 0; k < n; ++k) {
    const double pos = static_cast<double>(k) / (n - 1) * m;
    const int a = std::min(static_cast<int>(pos), m - 1);
    const double c = cum[a] + (pos - a) * (cum[a + 1] - cum[a]);
    psi[k] = 0.5 + 0.5 * c / cum[m];
  }
  return psi;
}

/// depth(i) of the fluid rows (rows with kind 0); wall rows keep theirs.
template <class ExecSpace, int Dim, class Kernel>
void computeWallDistance(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w, WallDistanceMethod method,
                         const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind,
                         const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                         const Kokkos::View<const double*, typename ExecSpace::memory_space>& fraction_table,
                         const ScalarView<typename ExecSpace::memory_space>& depth) {
  const double rc = w.radius();
  const int nt = static_cast<int>(fraction_table.extent(0));
  Kokkos::parallel_for(
      "Isph::WallDistance", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        if (kind(i) != 0) return;
        bool near_wall = false;
        double d = rc, psi = volume(i) * w.value(0.0);
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          if (kind(j) != 1) {  // fluid, or an open boundary's particles (the fluid goes on there)
            psi += volume(i) * w.value(rn);
            return;
          }
          near_wall = near_wall || w.value(rn) > 0.0;
          double nr = 0.0;  // n_j . (x_i - x_j)
          for (int a = 0; a < Dim; ++a) nr += normal(j, a) * r[a];
          d = Kokkos::Experimental::fmin(d, nr - depth(j));
        });
        if (!near_wall) {
          depth(i) = rc;
          return;
        }
        if (method == WallDistanceMethod::Holmes) {  // invert the monotone table psi(d)
          int k = 0;
          while (k + 2 < nt && fraction_table(k + 1) < psi) ++k;
          const double lo = fraction_table(k), hi = fraction_table(k + 1);
          const double t = hi > lo ? Kokkos::Experimental::fmin(Kokkos::Experimental::fmax((psi - lo) / (hi - lo), 0.0), 1.0) : 1.0;
          d = (k + t) * rc / (nt - 1);
        }
        depth(i) = d;
      });
}

}  // namespace Isph
