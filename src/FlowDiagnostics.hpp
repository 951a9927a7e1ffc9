// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A run's errors against an exact solution and its health, over all ranks (the local
/// reductions are kernels/ReferenceError.hpp and kernels/KernelProbe.hpp).
#include "Particles.hpp"
#include <kernels/KernelProbe.hpp>
#include <kernels/ReferenceError.hpp>
#include <cmath>
#include <mpi.h>
#include <utility>

namespace Isph {

struct FlowErrors {
  double velocity_rms, velocity_max, pressure_rms, velocity_rms_relative, kinetic_energy;
  static FlowErrors none() {
    const double nan = std::nan("");
    return {nan, nan, nan, nan, 0.0};
  }
};

/// The owned fluid particles against `flow` at time t: RMS and max velocity error, RMS pressure
/// error up to a constant, relative RMS velocity error, mean kinetic energy (equal weights).
template <int Dim, class Flow> FlowErrors flowErrors(MPI_Comm comm, const Particles<Dim>& P, const Flow& flow, double t) {
  const ExecSpace space;
  const ConstPointView<Dim, MemSpace> x = P.x, u = P.u;
  const ConstScalarView<MemSpace> p = P.p;
  const Kokkos::View<const int*, MemSpace> kind = P.kind;
  ReferenceErrorSums s = referenceErrorSums(space, P.n_owned, flow, t, x, u, p, kind);
  MPI_Allreduce(MPI_IN_PLACE, &s, ReferenceErrorSums::n, MPI_DOUBLE, MPI_SUM, comm);
  const double p_mean = s.p / s.count, pe_mean = s.pe / s.count;
  double dp2 = pressureErrorSum(space, P.n_owned, flow, t, p_mean, pe_mean, x, p, kind);
  double dumax = velocityErrorMax(space, P.n_owned, flow, t, x, u, kind);
  MPI_Allreduce(MPI_IN_PLACE, &dp2, 1, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &dumax, 1, MPI_DOUBLE, MPI_MAX, comm);
  const double rms = std::sqrt(s.du2 / s.count);
  return {rms, std::sqrt(dumax), std::sqrt(dp2 / s.count), rms / std::sqrt(s.u2 / s.count), s.ke / s.count};
}

/// Mean kinetic energy per unit mass of the fluid particles (equal weights) and whether it and
/// the pressure are finite.
template <int Dim> std::pair<double, bool> fluidHealth(MPI_Comm comm, const Particles<Dim>& P) {
  ReferenceErrorSums s =
      fluidEnergySums(ExecSpace(), P.n_owned, ConstPointView<Dim, MemSpace>(P.u), ConstScalarView<MemSpace>(P.p), Kokkos::View<const int*, MemSpace>(P.kind));
  MPI_Allreduce(MPI_IN_PLACE, &s, ReferenceErrorSums::n, MPI_DOUBLE, MPI_SUM, comm);
  return {s.ke / s.count, std::isfinite(s.ke) && std::isfinite(s.p)};
}

/// Shepard samples of u_c at the 2D points (px[k], py[k]), k < count, over all ranks.
template <class Kernel>
void probeComponent(MPI_Comm comm, const Particles<2>& P, const Kernel& w, const double* px, const double* py, int count, int c, double* out) {
  std::vector<double> sums(2 * count);
  for (int k = 0; k < count; ++k) {
    const auto s = probeComponent(ExecSpace(), P.n_owned, w, px[k], py[k], c, ConstPointView<2, MemSpace>(P.x), ConstPointView<2, MemSpace>(P.u),
                                  ConstScalarView<MemSpace>(P.volume), Kokkos::View<const int*, MemSpace>(P.kind));
    sums[2 * k] = s.first;
    sums[2 * k + 1] = s.second;
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), 2 * count, MPI_DOUBLE, MPI_SUM, comm);
  for (int k = 0; k < count; ++k) out[k] = sums[2 * k] / sums[2 * k + 1];
}

/// {sum V u_c, sum V} over the fluid particles of all ranks.
template <int Dim> std::pair<double, double> fluidFlux(MPI_Comm comm, const Particles<Dim>& P, int c) {
  const auto s =
      fluidFlux(ExecSpace(), P.n_owned, c, ConstPointView<Dim, MemSpace>(P.u), ConstScalarView<MemSpace>(P.volume), Kokkos::View<const int*, MemSpace>(P.kind));
  double sums[2] = {s.first, s.second};
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, comm);
  return {sums[0], sums[1]};
}

}  // namespace Isph
