// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief How the particles move in a step (docs/METHOD.md §2, step 4): to the midpoint x^n +
/// dt/2 u^n where the step's operators are built, then x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2; with
/// Xu shifting (Lagrangian: the fields follow to first order) or ALE's shift (from x^n, half of it
/// by the midpoint; the velocity rows carry u along it, the pressure follows it); and how far they
/// have gone since the last rebuild, which decides the next one. Fixed particles do none of it.
/// The projection solver owns one and lends it its particles, discretization and work arrays.
#include "Discretization.hpp"
#include "ProjectionSettings.hpp"
#include "StepMode.hpp"
#include "StepPhysics.hpp"
#include "StepWork.hpp"
#include <kernels/Advection.hpp>
#include <kernels/FieldChecks.hpp>
#include <kernels/ParticleShift.hpp>
#include <kernels/ShiftCorrection.hpp>
#include <kernels/StepStart.hpp>
#include <algorithm>
#include <cmath>

namespace Isph {

template <int Dim, class Kernel> class ParticleMotion {
public:
  ParticleMotion(MPI_Comm comm, const ProjectionSettings& s, const StepMode& mode, Particles<Dim>& P, Discretization<Dim, Kernel>& disc, StepWork<Dim>& w)
      : comm_(comm), s_(s), mode_(mode), P_(P), disc_(disc), w_(w) {}
  ParticleMotion(const ParticleMotion&) = delete;  // holds references into its solver
  ParticleMotion& operator=(const ParticleMotion&) = delete;

  /// The list must hold every pair within the support at the step's midpoint positions: due when
  /// the displacement since the rebuild plus the half step (and ALE's half shift) can exceed skin/2.
  bool rebuildDue(double skin, double max_speed) const {
    if (!mode_.moving()) return false;  // fixed particles: one list for the whole run
    return s_.rebuild_every_step || 2.0 * (max_displacement_ + 0.5 * (s_.dt * max_speed + shiftBound())) >= skin;
  }
  /// The skin a rebuild takes: the configured one, with room for the half step to the midpoint.
  double skin(double max_speed) const { return mode_.moving() ? std::max(s_.skin, 1.1 * (s_.dt * max_speed + shiftBound())) : s_.skin; }
  /// A rebuild happened: displacements count from here (w.x_ref).
  void rebuilt() { max_displacement_ = 0.0; }

  /// ALE: this step's shift du dt from the distribution at x^n, before the rebuild check (which
  /// then bounds the move by the shift's measured size); the halo must hold x^n
  /// (holdsCurrentPositions()). Again after a rebuild (its migration reorders the particles).
  void aleShift() {
    shiftDisplacement(mode_.walled());
    double m = maxSquaredNorm(ExecSpace(), disc_.numFluid(), cpoints(w_.shift));
    MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, comm_);
    ale_shift_ = std::sqrt(m);
  }
  /// The halo's pairs still include every pair within the support at the current positions.
  bool holdsCurrentPositions(double skin) const { return 2.0 * max_displacement_ < skin; }

  /// The step's start (x^n, u^n, p^n kept for the move and a restore) and the move to the midpoint
  /// (ALE: with half of the shift aleShift() took).
  void toMidpoint() {
    const int moving = mode_.moving() ? disc_.numFluid() : 0;  // walls stay where they are
    beginStep(ExecSpace(), P_.n_owned, moving, 0.5 * s_.dt, P_.x, cpoints(P_.u), ConstScalarView<MemSpace>(P_.p), w_.x_old, w_.un, w_.p_old);
    if (mode_.ale()) applyShift(ExecSpace(), moving, cpoints(w_.shift), P_.x, 0.5);  // half of du dt by the midpoint
  }

  /// x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2, then the shift; the largest displacement since the rebuild.
  void advect() {
    if (!mode_.moving()) return;
    const int nf = disc_.numFluid();
    if (mode_.ale()) followShiftWithPressure();
    advectTrapezoidal(ExecSpace(), nf, 0.5 * s_.dt, cpoints(w_.x_old), w_.un, cpoints(P_.u), P_.x);
    if (mode_.ale())
      applyShift(ExecSpace(), nf, cpoints(w_.shift), P_.x);  // x^n + dt (u^n + u^{n+1})/2 + du dt (the fields followed it)
    else if (s_.shifting > 0.0)
      shift();
    double m = maxSquaredDisplacement(ExecSpace(), nf, cpoints(P_.x), cpoints(w_.x_ref));
    MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, comm_);
    max_displacement_ = std::sqrt(m);
  }

private:
  static ConstPointView<Dim, MemSpace> cpoints(const PointView<Dim, MemSpace>& v) { return v; }

  /// How far ALE's shift moves a particle this step: measured by aleShift() (before the first,
  /// the cap of kernels/ParticleShift.hpp, 0.1 of the mean neighbour distance, below the support radius).
  double shiftBound() const { return mode_.ale() ? ale_shift_ : 0.0; }

  /// w.shift for the fluid rows from the pairs where the particles are now; along_walls: the
  /// walls push and the fluid near them moves only along them (the walls stay).
  void shiftDisplacement(bool along_walls) {
    disc_.halo().update(P_.x, true);
    disc_.select(P_);
    const double amplitude = s_.shifting * s_.speed * s_.dt;
    if (!along_walls) {
      shiftParticles(ExecSpace(), disc_.neighborhood(), disc_.kernel().radius(), amplitude, w_.shift);
    } else {
      Neighborhood<Dim, MemSpace> fluid = disc_.neighborhood();
      fluid.n_rows = disc_.numFluid();
      shiftParticlesAlongWalls(ExecSpace(), fluid, disc_.kernel().radius(), amplitude, Kokkos::View<const int*, MemSpace>(P_.kind), cpoints(P_.normal),
                               w_.shift);
    }
    if (pieces_)
      for (auto* piece : *pieces_) piece->constrainShift(disc_, P_, w_.shift);
  }

  /// p += dr . grad p, the gradient at the current geometry: how the pressure follows a shift,
  /// after the Lagrangian move (shift()) and for ALE, whose velocity rows carry u along it. The
  /// incremental projection does not make up a pressure that lags by dr: without it, ALE
  /// Taylor-Green at Re 1000 (64 per side, t = 10) had 7.51e-3 (3.26e-3 with it) and 6.86e-2 at
  /// CFL 1 (1.09e-2).
  void followShiftWithPressure() {
    disc_.halo().update(P_.p);
    disc_.gradient(P_, P_.p, w_.grad);
    shiftScalar(ExecSpace(), disc_.numFluid(), cpoints(w_.shift), cpoints(w_.grad), P_.p);
  }

  /// Shifting: particles pushed towards a uniform distribution, fields following to first
  /// order (gradients before the move).
  void shift() {
    const int nf = disc_.numFluid();
    shiftDisplacement(false);  // at the positions after the move, not at the midpoint
    followShiftWithPressure();
    disc_.velocityGradient(P_, P_.u, w_.grad_u);  // u's ghosts are current since the projection
    shiftVector(ExecSpace(), nf, cpoints(w_.shift), ConstTensorView<Dim, MemSpace>(w_.grad_u), P_.u);
    applyShift(ExecSpace(), nf, cpoints(w_.shift), P_.x);
  }

  MPI_Comm comm_;
  const ProjectionSettings& s_;
  const StepMode& mode_;
  Particles<Dim>& P_;
  Discretization<Dim, Kernel>& disc_;
  StepWork<Dim>& w_;
  double max_displacement_ = 0.0;
  double ale_shift_ = 0.1 * disc_.kernel().radius();  ///< the last aleShift()'s largest shift
  const PhysicsList<Dim, Kernel>* pieces_ = nullptr;

public:
  /// The physics pieces that may constrain the shift (the solver's; not owned).
  void setPieces(const PhysicsList<Dim, Kernel>* pieces) { pieces_ = pieces; }
};

}  // namespace Isph
