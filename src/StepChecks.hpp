// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The step's health checks over all ranks (the local reductions are kernels/FieldChecks.hpp).
/// Each returns what went wrong, "" when nothing did, and the same on every rank.
#include "LinearSystems.hpp"
#include "Particles.hpp"
#include <kernels/FieldChecks.hpp>
#include <kernels/NeighborList.hpp>
#include <cmath>
#include <cstdio>
#include <mpi.h>
#include <string>

namespace Isph {

/// A solve that did not converge or threw (the library's message).
inline std::string solveCheck(const SolveStats& s, const std::string& what) {
  if (s.converged) return "";
  if (!s.message.empty()) return what + " solve failed: " + s.message;
  char tol[32], loss[160] = ")";
  std::snprintf(tol, sizeof tol, "%.3e", s.achieved_tolerance);
  if (s.loss_of_accuracy) std::snprintf(loss, sizeof loss, "; Belos: loss of accuracy, the true residual |b - A x| / |b| is %.3e)", s.true_residual);
  return what + " solve did not converge (" + std::to_string(s.iterations) + " iterations, achieved tolerance " + tol + loss;
}

/// NaN or Inf in the owned rows 0 ... n - 1 of v (n x columns).
template <class View> std::string nonFiniteCheck(MPI_Comm comm, int n, const View& v, const std::string& what) {
  long long bad = countNonFinite(ExecSpace(), n, v);
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return bad > 0 ? "non-finite values in " + what + " at " + std::to_string(bad) + " particles" : "";
}

/// Positions finite, none further than half a box from where the step began (a blown-up step),
/// nor outside the box along a non-periodic direction.
template <int Dim>
std::string escapeCheck(MPI_Comm comm, int n, const Box<Dim>& box, const PointView<Dim, MemSpace>& x, const PointView<Dim, MemSpace>& x_old) {
  long long bad = countEscaped(ExecSpace(), n, box, ConstPointView<Dim, MemSpace>(x), ConstPointView<Dim, MemSpace>(x_old));
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return bad > 0 ? std::to_string(bad) + " particles left the domain or moved more than half a box in one step (non-finite or blown-up velocity)" : "";
}

/// At a rebuild: the fullest neighbourhood against what a uniform lattice would have in a ball
/// of radius `cutoff` (more than `factor` times as many: particles clustering).
template <int Dim>
std::string neighborCheck(MPI_Comm comm, const NeighborList<MemSpace>& list, int n_owned, const Box<Dim>& box, double cutoff, double factor) {
  unsigned long long m = maxRowLength(ExecSpace(), n_owned, list.offset);
  MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  long long n = n_owned, total = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  double volume = 1.0;
  for (int d = 0; d < Dim; ++d) volume *= box.length(d);
  const double rc = cutoff, ball = Dim == 2 ? M_PI * rc * rc : 4.0 / 3.0 * M_PI * rc * rc * rc;
  const double expected = ball * static_cast<double>(total) / volume;
  if (m > factor * expected + 1)
    return "a particle has " + std::to_string(m) + " neighbours, " + std::to_string(static_cast<double>(m) / expected) + " times the expected " +
           std::to_string(static_cast<int>(expected)) + " (particles clustering)";
  return "";
}

/// Periodic images need the box to hold two cutoffs (kernel support plus the skin that covers
/// `moved`, the distance a particle moves per step).
template <int Dim> std::string periodicRoomCheck(const Box<Dim>& box, double cutoff, double moved) {
  for (int d = 0; d < Dim; ++d)
    if (box.periodic[d] && 2.0 * cutoff > box.length(d))
      return "particles move " + std::to_string(moved) + " per step: with the kernel support that exceeds half the periodic box (" +
             std::to_string(0.5 * box.length(d)) + "); lower time.dt or time.cfl";
  return "";
}

/// max |u| over the owned rows of all ranks.
template <int Dim> double maxSpeed(MPI_Comm comm, int n, const PointView<Dim, MemSpace>& u) {
  double m = maxSquaredNorm(ExecSpace(), n, ConstPointView<Dim, MemSpace>(u));
  MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, comm);
  return std::sqrt(m);
}

/// max |a - b| / max |b| over the owned rows of all ranks (max |a - b| where b is zero).
template <class View> double relativeMaxDifference(MPI_Comm comm, int n, const View& a, const View& b) {
  const auto dm = maxDifference(ExecSpace(), n, a, b);
  double d[2] = {dm.first, dm.second};
  MPI_Allreduce(MPI_IN_PLACE, d, 2, MPI_DOUBLE, MPI_MAX, comm);
  return d[1] > 0.0 ? d[0] / d[1] : d[0];
}

}  // namespace Isph
