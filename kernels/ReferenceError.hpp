// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A particle field against an exact solution `flow` (velocity(x, t, u), pressure(x, t)):
/// the field set from it (initial states), and the local sums, maxima and kinetic energy of the
/// fluid rows (kind 0) that src/FlowDiagnostics.hpp combines over ranks.
#include "FieldSums.hpp"
#include "Types.hpp"

namespace Isph {

struct ReferenceErrorFields {  // sums over the fluid rows
  double du2 = 0, u2 = 0, dp2 = 0, p = 0, pe = 0, count = 0, ke = 0;
};
using ReferenceErrorSums = FieldSums<ReferenceErrorFields>;

/// u, p = the exact solution at time t, rows 0 ... n - 1.
template <class ExecSpace, int Dim, class Flow>
void setFromReference(const ExecSpace& space, int n, const Flow& flow, double t, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                      const PointView<Dim, typename ExecSpace::memory_space>& u, const ScalarView<typename ExecSpace::memory_space>& p) {
  Kokkos::parallel_for(
      "Isph::ReferenceError::set", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        double xi[Dim], ue[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        flow.velocity(xi, t, ue);
        for (int d = 0; d < Dim; ++d) u(i, d) = ue[d];
        p(i) = flow.pressure(xi, t);
      });
}

/// sum |u - u_e|^2, sum |u_e|^2, sum p, sum p_e, count and sum |u|^2/2 over the fluid rows.
template <class ExecSpace, int Dim, class Flow>
ReferenceErrorSums referenceErrorSums(const ExecSpace& space, int n, const Flow& flow, double t, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                      const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                                      const ConstScalarView<typename ExecSpace::memory_space>& p,
                                      const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind) {
  ReferenceErrorSums out;
  Kokkos::parallel_reduce(
      "Isph::ReferenceError::sums", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, ReferenceErrorSums& a) {
        if (kind(i) != 0) return;
        double xi[Dim], ue[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        flow.velocity(xi, t, ue);
        const double pe = flow.pressure(xi, t);
        for (int d = 0; d < Dim; ++d) {
          a.du2 += (u(i, d) - ue[d]) * (u(i, d) - ue[d]);
          a.u2 += ue[d] * ue[d];
          a.ke += 0.5 * u(i, d) * u(i, d);
        }
        a.p += p(i);
        a.pe += pe;
        a.count += 1.0;
      },
      Kokkos::Sum<ReferenceErrorSums>(out));
  return out;
}

/// sum ((p - p_mean) - (p_e - pe_mean))^2 over the fluid rows (pressure up to a constant).
template <class ExecSpace, int Dim, class Flow>
double pressureErrorSum(const ExecSpace& space, int n, const Flow& flow, double t, double p_mean, double pe_mean,
                        const ConstPointView<Dim, typename ExecSpace::memory_space>& x, const ConstScalarView<typename ExecSpace::memory_space>& p,
                        const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind) {
  double dp2 = 0.0;
  Kokkos::parallel_reduce(
      "Isph::ReferenceError::pressure", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) != 0) return;
        double xi[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        const double e = (p(i) - p_mean) - (flow.pressure(xi, t) - pe_mean);
        a += e * e;
      },
      dp2);
  return dp2;
}

/// max |u - u_e|^2 over the fluid rows.
template <class ExecSpace, int Dim, class Flow>
double velocityErrorMax(const ExecSpace& space, int n, const Flow& flow, double t, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                        const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                        const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind) {
  double m = 0.0;
  Kokkos::parallel_reduce(
      "Isph::ReferenceError::velocityMax", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) != 0) return;
        double xi[Dim], ue[Dim], e2 = 0.0;
        for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
        flow.velocity(xi, t, ue);
        for (int d = 0; d < Dim; ++d) e2 += (u(i, d) - ue[d]) * (u(i, d) - ue[d]);
        a = Kokkos::Experimental::fmax(a, e2);
      },
      Kokkos::Max<double>(m));
  return m;
}

/// sum |u|^2/2, sum p and count over the fluid rows (the run's health check).
template <class ExecSpace, int Dim>
ReferenceErrorSums fluidEnergySums(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& u,
                                   const ConstScalarView<typename ExecSpace::memory_space>& p,
                                   const Kokkos::View<const int*, typename ExecSpace::memory_space>& kind) {
  ReferenceErrorSums out;
  Kokkos::parallel_reduce(
      "Isph::ReferenceError::energy", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, ReferenceErrorSums& a) {
        if (kind(i) != 0) return;
        for (int d = 0; d < Dim; ++d) a.ke += 0.5 * u(i, d) * u(i, d);
        a.p += p(i);
        a.count += 1.0;
      },
      Kokkos::Sum<ReferenceErrorSums>(out));
  return out;
}

}  // namespace Isph
