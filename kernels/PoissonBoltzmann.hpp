// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Newton's method for the Poisson-Boltzmann equation of a symmetric z:z electrolyte,
///   lap psi = kappa^2 g(psi),  g = sinh (nonlinear) or g = psi (Debye-Hueckel),
/// psi in units of the thermal voltage k_B T / z e, kappa the inverse Debye length. The
/// Laplacian is given as rows a_k on the neighbour list's pattern with the walls folded in
/// (kernels/ScalarWallRows.hpp: lap psi_i = sum_k a_k psi_k + known_i). One Newton step solves
/// J delta = F with
///   F_i = sum_k a_k psi_k + known_i - kappa^2 g(psi_i),   J = -dF/dpsi = -a + kappa^2 g'(psi_i) I,
/// and psi += delta. Wall rows are the identity (delta = 0).
#include "PairLoop.hpp"

namespace Isph {

struct PbModel {
  double kappa2 = 1.0;  ///< kappa^2 = 1 / (Debye length)^2
  bool linear = false;  ///< Debye-Hueckel: g(psi) = psi
  KOKKOS_INLINE_FUNCTION double g(double psi) const { return linear ? psi : Math::sinh(psi); }
  KOKKOS_INLINE_FUNCTION double dg(double psi) const { return linear ? 1.0 : Math::cosh(psi); }
};

/// The Newton system at psi (ghosts current): J's values on the pattern and F (rows of `nb`, the
/// owned particles, fluid first); returns sum_i F_i^2 over this rank's rows.
template <class ExecSpace, int Dim>
double pbNewtonSystem(const ExecSpace& space, const Neighborhood<Dim, typename ExecSpace::memory_space>& nb, int n_fluid, const PbModel& m,
                      const Kokkos::View<const size_t*, typename ExecSpace::memory_space>& diag, const ConstScalarView<typename ExecSpace::memory_space>& rows,
                      const ConstScalarView<typename ExecSpace::memory_space>& known, const ConstScalarView<typename ExecSpace::memory_space>& psi,
                      const ScalarView<typename ExecSpace::memory_space>& values, const MultiColumnView<typename ExecSpace::memory_space>& residual) {
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "Isph::PbNewtonSystem", Kokkos::RangePolicy<ExecSpace>(space, 0, nb.n_rows),
      KOKKOS_LAMBDA(int i, double& s) {
        if (i >= n_fluid) {
          for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) values(k) = 0.0;
          values(diag(i)) = 1.0;
          residual(i, 0) = 0.0;
          return;
        }
        double lap = known(i);
        for (size_t k = nb.offset(i); k < nb.offset(i + 1); ++k) {
          lap += rows(k) * psi(nb.index(k));
          values(k) = -rows(k);
        }
        values(diag(i)) += m.kappa2 * m.dg(psi(i));
        const double f = lap - m.kappa2 * m.g(psi(i));
        residual(i, 0) = f;
        s += f * f;
      },
      sum);
  return sum;
}

/// psi += delta on the fluid rows; returns max |delta| over them.
template <class ExecSpace>
double pbUpdate(const ExecSpace& space, int n_fluid, const MultiColumnView<typename ExecSpace::memory_space>& delta,
                const ScalarView<typename ExecSpace::memory_space>& psi) {
  double largest = 0.0;
  Kokkos::parallel_reduce(
      "Isph::PbUpdate", Kokkos::RangePolicy<ExecSpace>(space, 0, n_fluid),
      KOKKOS_LAMBDA(int i, double& mx) {
        psi(i) += delta(i, 0);
        mx = Math::max(mx, Math::abs(delta(i, 0)));
      },
      Kokkos::Max<double>(largest));
  return largest;
}

}  // namespace Isph
