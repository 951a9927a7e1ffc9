// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Surface tension as a pairwise force (the shape of Tartakovsky & Panchenko 2016): a pair
/// of particles of different fluids within the support H pushes apart with
///   F_ij = s cos(3 pi r / (2 H)) r_ij / r,   r_ij = x_i - x_j, r = |r_ij| < H.
/// Pairs of one fluid need no force of their own: it would sum to zero in a uniform fluid and act
/// as a pressure where it does not, which the incompressible pressure takes up; only the difference
/// across the interface is surface tension. The interface's energy per area (pairs straddling a
/// plane, continuum number density n = 1 / V) gives the tension
///   sigma = lambda s,   lambda = (2/3) n^2 H^4 I_3 (2D),  (pi/4) n^2 H^5 I_4 (3D),
///   I_k = int_0^1 x^k cos(3 pi x / 2) dx
/// (pairwiseLambda). I_k < 0: the pairs beyond H/3 (all but the nearest neighbours) repel for
/// s < 0, which sigma > 0 asks. Walls (Young's law): a wall particle pushes the second fluid with
/// s_w = -s cos(theta) (theta through the second fluid; the first fluid feels nothing of walls),
/// so sigma_w2 - sigma_w1 = -sigma cos(theta).
///
/// The forces reach the step as the divergence of the pairs' (virial) stress, not as the sums
/// sum_j F_ij / (rho_i V_i): the pairs push both fluids away from the interface, a normal pressure
/// one particle wide 8x Laplace's sigma / R (a flat interface's first rows: accelerations 630 and
/// 400 at sigma = rho = 1, 32 across), which the approximate projection cannot absorb (the static droplet's
/// first step 0.67 in speed at 32 across; unstable at 64 by t = 0.04). As a stress, its isotropic part is
/// -(1/rho) grad pi in the step's own operator, which the pressure balances exactly; fluidMean
/// smooths the stress over the kernel before the divergence (the lattice's staircase otherwise
/// drives currents that grow: with one pass the 64-across droplet's largest speed was 2.9 at
/// t = 1, with three 0.0078).
#include "PairLoop.hpp"
#include <cmath>

namespace Isph {

/// lambda of sigma = lambda s for the support H and particle volume V (the continuum estimate;
/// the energy's mean over a square lattice's directions is within 0.2% of it at H = 3 dx, while
/// the pairs' stress on that lattice carries 0.84 sigma along an axis, 1.05 along the diagonal,
/// 0.92 on average: a lattice is anisotropic, a disordered arrangement less so).
inline double pairwiseLambda(int dim, double support, double volume) {
  const double a = 1.5 * M_PI, n = 1.0 / volume;
  const double i3 = -1.0 / a + 6.0 / (a * a * a) + 6.0 / (a * a * a * a);  // sin a = -1, cos a = 0
  const double i4 = -1.0 / a + 12.0 / (a * a * a) - 24.0 / std::pow(a, 5);
  return dim == 2 ? (2.0 / 3.0) * n * n * std::pow(support, 4) * i3 : 0.25 * M_PI * n * n * std::pow(support, 5) * i4;
}

/// The fluid pairs' (virial, Irving-Kirkwood) stress on the rows 0 ... nb.n_rows - 1, row by row:
///   sigma_i = -(1 / (2 V_i)) sum_j F_ij (x) r_ij   (i, j of kind 0 and different colours),
/// whose divergence is the pairs' force density. colour: current on ghosts.
template <class ExecSpace, int Dim>
void pairStress(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, double support, double s,
                const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& colour,
                const ConstScalarView<typename ExecSpace::memory_space>& volume, const PointView<Dim, typename ExecSpace::memory_space> (&stress)[Dim]) {
  const double k = 1.5 * M_PI / support;
  PointView<Dim, typename ExecSpace::memory_space> row[3] = {stress[0], stress[Dim > 1 ? 1 : 0], stress[Dim > 2 ? 2 : 0]};  // captured by value
  Kokkos::parallel_for(
      "Isph::PairwiseForce::stress", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows), KOKKOS_LAMBDA(int i) {
        const bool fluid = kind(i) == 0, second = colour(i) > 0.5;
        double t[Dim][Dim] = {};
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          if (!fluid || rn >= support || kind(j) != 0 || (colour(j) > 0.5) == second) return;
          const double c = s * Math::cos(k * rn) / rn;  // F_ij = c r_ij
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) t[a][b] += c * r[a] * r[b];
        });
        const double m = -0.5 / volume(i);
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) row[a](i, b) = m * t[a][b];
      });
}

/// accel on the fluid rows 0 ... n_fluid - 1: the stress's divergence over rho as the step takes
/// (1/rho) grad p (kernels/DensityWeightedGradient.hpp: the pair means 2 / (rho_i + rho_j), the
/// corrected gradient), so the stress's isotropic part -pi I gives exactly -(1/rho) grad pi, which
/// the pressure balances (the pairs' normal pressure at the interface, a bump one particle wide that
/// the projection could not take as a pair force). stress: current on ghosts.
template <class ExecSpace, int Dim, class Kernel>
void stressDivergence(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const Kernel& w,
                      const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstTensorView<Dim, typename ExecSpace::memory_space>& G,
                      const ConstScalarView<typename ExecSpace::memory_space>& density, const PointView<Dim, typename ExecSpace::memory_space> (&stress)[Dim],
                      const PointView<Dim, typename ExecSpace::memory_space>& accel) {
  PointView<Dim, typename ExecSpace::memory_space> row[3] = {stress[0], stress[Dim > 1 ? 1 : 0], stress[Dim > 2 ? 2 : 0]};
  Kokkos::parallel_for(
      "Isph::PairwiseForce::divergence", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid), KOKKOS_LAMBDA(int i) {
        double f[Dim] = {};
        const double rho_i = density(i);
        nb.forPairs(i, [&](size_t, int j, const double(&r)[Dim], double rn) {
          const double c = 2.0 / (rho_i + density(j)) * w.derivativeOverR(rn) * volume(j);
          double q[Dim];  // G_i grad W_ij V_j times the pair mean of 1/rho
          for (int m = 0; m < Dim; ++m) {
            q[m] = 0.0;
            for (int n = 0; n < Dim; ++n) q[m] += G(i, m, n) * r[n] * c;
          }
          for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) f[a] += (row[a](j, b) - row[a](i, b)) * q[b];
        });
        for (int a = 0; a < Dim; ++a) accel(i, a) = f[a];
      });
}

/// out_i = sum_j W_ij V_j f_j / sum_j W_ij V_j over the rows 0 ... n - 1 (kind 0 neighbours and i
/// itself; f current on ghosts).
template <class ExecSpace, int Dim, class Kernel>
void fluidMean(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n, const Kernel& w,
               const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& volume,
               const ConstPointView<Dim, typename ExecSpace::memory_space>& f, const PointView<Dim, typename ExecSpace::memory_space>& out) {
  Kokkos::parallel_for(
      "Isph::PairwiseForce::fluidMean", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const double w0 = w.value(0.0) * volume(i);
        double den = w0, s[Dim];
        for (int d = 0; d < Dim; ++d) s[d] = w0 * f(i, d);
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
          if (kind(j) != 0) return;
          const double c = w.value(rn) * volume(j);
          den += c;
          for (int d = 0; d < Dim; ++d) s[d] += c * f(j, d);
        });
        for (int d = 0; d < Dim; ++d) out(i, d) = s[d] / den;
      });
}

}  // namespace Isph

namespace Isph {

/// The walls' energy density at the fluid rows 0 ... n_fluid - 1 (kind 1 neighbours):
///   phi_i = (s_wall / V_i) sum_w (-1 - sin(3 pi r / 2H)) 2H / (3 pi),
/// the potential of the walls' pull F = s_wall cos(3 pi r / 2H) on a particle of the second
/// fluid, per volume. The second fluid then feels -c grad phi = phi grad c - grad(c phi): the
/// gradient the pressure takes, and phi grad c, a force on the interface where it meets the
/// wall whose sum along the interface is the wall's energy per area, sigma_w2 - sigma_w1 =
/// -sigma cos(theta): Young's. (As a stress, the walls' share lived on wall rows whose pressure
/// cannot balance it: unstable within 0.25 time units.)
template <class ExecSpace, int Dim>
void wallEnergy(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, double support, double s_wall,
                const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind, const ConstScalarView<typename ExecSpace::memory_space>& volume,
                const ScalarView<typename ExecSpace::memory_space>& phi) {
  const double k = 1.5 * M_PI / support, c = s_wall / k;
  Kokkos::parallel_for(
      "Isph::PairwiseForce::wallEnergy", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid), KOKKOS_LAMBDA(int i) {
        double e = 0.0;
        nb.forPairs(i, [&](size_t, int j, const double(&)[Dim], double rn) {
          if (kind(j) == 1 && rn < support) e += c * (-1.0 - Math::sin(k * rn));
        });
        phi(i) = e / volume(i);
      });
}

/// pull = phi weighted / rho0 on the fluid rows 0 ... n_fluid - 1 (weighted = rho0 (1/rho) grad c),
/// zero on the rows n_fluid ... n_rows - 1.
template <class ExecSpace, int Dim>
void wallPull(const ExecSpace& space, int n_fluid, int n_rows, double rho0, const ConstScalarView<typename ExecSpace::memory_space>& phi,
              const ConstPointView<Dim, typename ExecSpace::memory_space>& weighted, const PointView<Dim, typename ExecSpace::memory_space>& pull) {
  Kokkos::parallel_for(
      "Isph::PairwiseForce::wallPull", Kokkos::RangePolicy<ExecSpace>(space, 0, n_rows), KOKKOS_LAMBDA(int i) {
        const double c = i < n_fluid ? phi(i) / rho0 : 0.0;
        for (int d = 0; d < Dim; ++d) pull(i, d) = c * weighted(i, d);
      });
}

/// accel += pull on the rows 0 ... n - 1.
template <class ExecSpace, int Dim>
void addPull(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& pull,
             const PointView<Dim, typename ExecSpace::memory_space>& accel) {
  Kokkos::parallel_for(
      "Isph::PairwiseForce::addPull", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) accel(i, d) += pull(i, d);
      });
}

}  // namespace Isph
