// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The continuum surface force (Brackbill et al. 1992) from the smoothed colour's gradient
/// n = grad c~: the unit normal n^ = n / |n| where |n| h >= threshold (else none: far from the
/// interface its direction is noise), the curvature kappa = -div n^ over the neighbours that have
/// one, normalised by what the same pairs give for div x (Morris 2000: the sum over a partial
/// neighbourhood, divided by its share of the full one), and the acceleration
///   a_i = sigma kappa_i (1/rho) grad c   (c the particles' own colour, surfaceTensionForce).
/// div of the pairs: sum_j (n^_j - n^_i) . G_i grad W_ij V_j (the corrected gradient's weights,
/// for which sum over all j of (x_j - x_i) . G_i grad W_ij V_j = Dim).
#include "PairLoop.hpp"

namespace Isph {

/// n^ for the rows 0 ... n - 1 (zero where |n| h < threshold).
template <class ExecSpace, int Dim>
void unitNormals(const ExecSpace& space, int n, double h, double threshold, const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                 const PointView<Dim, typename ExecSpace::memory_space>& unit) {
  Kokkos::parallel_for(
      "Isph::UnitNormals", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        double m2 = 0.0;
        for (int d = 0; d < Dim; ++d) m2 += normal(i, d) * normal(i, d);
        const double m = Math::sqrt(m2);
        const double s = m * h >= threshold ? 1.0 / m : 0.0;
        for (int d = 0; d < Dim; ++d) unit(i, d) = normal(i, d) * s;
      });
}

/// shift -= (shift . n^) n^ on the rows 0 ... n - 1 (no change where there is no normal).
template <class ExecSpace, int Dim>
void shiftAlongInterface(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& unit,
                         const PointView<Dim, typename ExecSpace::memory_space>& shift) {
  Kokkos::parallel_for(
      "Isph::ShiftAlongInterface", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        double sn = 0.0;
        for (int d = 0; d < Dim; ++d) sn += shift(i, d) * unit(i, d);
        for (int d = 0; d < Dim; ++d) shift(i, d) -= sn * unit(i, d);
      });
}

/// kappa_i of the rows (unit: current on ghosts).
template <class ExecSpace, int Dim, class Kernel>
void interfaceCurvature(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                        const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                        const ConstPointView<Dim, typename ExecSpace::memory_space>& unit, const ScalarView<typename ExecSpace::memory_space>& kappa) {
  Kokkos::parallel_for(
      "Isph::InterfaceCurvature", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        double ui2 = 0.0;
        for (int d = 0; d < Dim; ++d) ui2 += unit(i, d) * unit(i, d);
        double k = 0.0;
        if (ui2 > 0.0) {
          double div = 0.0, share = 0.0;
          nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
            double uj2 = 0.0;
            for (int d = 0; d < Dim; ++d) uj2 += unit(j, d) * unit(j, d);
            if (uj2 == 0.0) return;
            double q[Dim];  // G_i grad W_ij V_j, grad W_ij = W'(r) r / r with r = x_i - x_j
            const double c = w.derivativeOverR(rn) * volume(j);
            for (int m = 0; m < Dim; ++m) {
              q[m] = 0.0;
              for (int n = 0; n < Dim; ++n) q[m] += G(i, m, n) * r[n] * c;
            }
            for (int d = 0; d < Dim; ++d) {
              div += (unit(j, d) - unit(i, d)) * q[d];
              share -= r[d] * q[d];  // (x_j - x_i) . q
            }
          });
          k = share > 0.0 ? -Dim * div / share : 0.0;
        }
        kappa(i) = k;
      });
}

/// The curvature averaged over the kernel with the weights |n_j| W_ij V_j (the particles nearest
/// the interface count most: the local curvature carries the lattice's staircase as noise that
/// grows as 1/dx), and the acceleration sigma kappa_i (1/rho) grad c of the rows, with
/// (1/rho) grad c = `weighted` / rho0 taken as the pressure's is (kernels/DensityWeightedGradient.hpp):
/// where kappa is uniform, p = sigma kappa c then balances it in the step's own operators
/// (balanced force, Francois et al. 2006), at any density ratio. kappa and normal: current on ghosts.
template <class ExecSpace, int Dim, class Kernel>
void surfaceTensionForce(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, const Kernel& w,
                         const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstPointView<Dim, typename ExecSpace::memory_space>& normal,
                         const ConstScalarView<typename ExecSpace::memory_space>& kappa, const ConstPointView<Dim, typename ExecSpace::memory_space>& weighted,
                         double sigma_over_rho0, const ScalarView<typename ExecSpace::memory_space>& kappa_mean,
                         const PointView<Dim, typename ExecSpace::memory_space>& accel) {
  Kokkos::parallel_for(
      "Isph::SurfaceTensionForce", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        auto weight = [&](int j, double wv) {
          double n2 = 0.0;
          for (int d = 0; d < Dim; ++d) n2 += normal(j, d) * normal(j, d);
          return kappa(j) != 0.0 ? Math::sqrt(n2) * wv * volume(j) : 0.0;
        };
        const double w0 = weight(i, w.value(0.0));
        double num = w0 * kappa(i), den = w0;
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
          const double c = weight(j, w.value(rn));
          num += c * kappa(j);
          den += c;
        });
        const double k = den > 0.0 ? num / den : 0.0;
        kappa_mean(i) = k;
        for (int d = 0; d < Dim; ++d) accel(i, d) = sigma_over_rho0 * k * weighted(i, d);
      });
}

}  // namespace Isph
