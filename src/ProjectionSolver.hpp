// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The implicit ISPH time step (REFERENCES.md §2): theta-scheme Helmholtz predictor for all
/// velocity components at once, pressure-increment Poisson solve, velocity correction, Lagrangian
/// advection, optional shifting. One step() reads top to bottom in phase order, one timer per phase.
///
/// The step's operators are built where the particles are at t^{n+1/2} (x^n + dt/2 u^n), and the
/// particles then move by dt (u^n + u^{n+1}) / 2: operators built at x^n would evaluate the
/// pressure gradient and the viscous term half a step away along the trajectories, a first-order
/// error in time that the projection cannot remove (measured: order 1.0 instead of 2 on the
/// Taylor-Green vortex at fixed CFL). For the same reason the projection does not ask for
/// div u^{n+1} = 0 on the midpoint geometry: the end-of-step values sit half a step away from
/// where they belong, and there div u^{n+1} = (dt/2) tr(grad u grad u) + O(dt^2) (measured
/// without it: a velocity error proportional to dt, independent of resolution, on ABC flow).
///
/// Walls (particles with wall data): the fluid rows come first; walls never move, their rows
/// are the identity in the velocity system (u = u_w) and the Neumann extension in the pressure
/// system, and the fluid rows see them through the mirror (kernels/WallMirror.hpp). A periodic
/// box skips all of it. With `advect = false` the particles stay in place (Eulerian form): the
/// advection term joins the velocity rows and the constraint is div u^{n+1} = 0 where they are.
#include "Discretization.hpp"
#include "LinearSystems.hpp"
#include "Migration.hpp"
#include "Partitioner.hpp"
#include "PhaseTimer.hpp"
#include <kernels/ParticleShift.hpp>
#include <string>

namespace Isph {

struct ProjectionSettings {
  double dt = 0.0;
  double theta = 0.5;            ///< 1/2 Crank-Nicolson, 1 backward Euler, 0 explicit (no Helmholtz solve)
  double viscosity = 1.0;        ///< kinematic, nu
  double density = 1.0;          ///< rho
  double skin = 0.0;             ///< neighbour-search skin (length)
  bool rebuild_every_step = false;
  double imbalance_threshold = 1.2;  ///< repartition when max/mean owned particles exceeds it
  double shifting = 0.0;         ///< Xu et al. coefficient C (0: no shifting)
  double speed = 1.0;            ///< velocity scale for the shifting amplitude U dt
  double neighbor_factor = 4.0;  ///< stop when a particle has this many times the expected neighbours
  bool singular_poisson = true;  ///< fully periodic: constant null space
  std::string null_space = "pin";    ///< pin (one row) or shift (regularise the diagonal)
  double null_space_shift = 1e-8;    ///< relative diagonal shift
  double body_force[3] = {0.0, 0.0, 0.0};  ///< g, acceleration on the fluid
  bool advect = true;  ///< false: particles stay where they are (Stokes flow, where the Lagrangian motion only disorders them)
  // walls (used when the particles have wall data)
  WallDistanceMethod wall_distance = WallDistanceMethod::Normals;
  double wall_min_distance = 0.0;  ///< lower bound of a fluid particle's wall distance (length)
  std::string wall_robin = "mirror";  ///< slip walls: mirror (Robin mirroring) or boundary_force (Pan et al.)
};

struct IterationCount {
  int min = 1 << 30, max = 0;
  long long sum = 0, count = 0;
  double setup_s = 0.0, solve_s = 0.0;
  void add(const SolveStats& s) {
    min = std::min(min, s.iterations);
    max = std::max(max, s.iterations);
    sum += s.iterations;
    ++count;
    setup_s += s.setup_seconds;
    solve_s += s.solve_seconds;
  }
  double mean() const { return count ? static_cast<double>(sum) / count : 0.0; }
};

/// Where a restarted run resumes (from a checkpoint).
struct RestartPoint {
  int step = 0;
  double time = 0.0;
  std::vector<double> boxes;  ///< the partition to keep (same rank count); empty: repartition
};

inline std::vector<std::string> projectionPhases() {
  return {"repartition", "migrate", "neighbors", "halo", "correction", "walls", "helmholtz", "poisson", "projection", "advection", "diagnostics", "output"};
}

template <int Dim, class Kernel> class ProjectionSolver {
public:
  ProjectionSolver(MPI_Comm comm, const Box<Dim>& box, const Kernel& w, const ProjectionSettings& s, const Teuchos::ParameterList& helmholtz,
                   const Teuchos::ParameterList& poisson, Particles<Dim> particles, PhaseTimer& timer, const RestartPoint& restart = {})
      : comm_(comm), box_(box), s_(s), P_(std::move(particles)), disc_(comm, box, w, s.skin), sys_(comm, helmholtz, poisson),
        partitioner_(comm), timer_(timer), time_(restart.time), steps_(restart.step) {
    MPI_Comm_rank(comm, &rank_);
    MPI_Comm_size(comm, &ranks_);
    if (P_.hasWalls()) {
      if (s_.theta == 0.0) throw std::invalid_argument("the explicit viscous term (theta = 0) is for periodic boxes only");
    }
    if (!s_.advect && s_.theta == 0.0) throw std::invalid_argument("fixed particles need the implicit velocity rows (theta in [0.5, 1])");
    if (P_.hasWalls()) {
      disc_.setWalls(s_.wall_distance, s_.wall_min_distance, s_.wall_robin == "boundary_force");
    }
    if (!restart.boxes.empty()) {  // resume on the partition the checkpoint was written with
      partitioner_.setBoxes(restart.boxes);
    } else if (ranks_ > 1) {  // one rank has nothing to balance
      auto t = timer_.time("repartition");
      migrate(comm_, P_, Kokkos::View<const int*, MemSpace>(partitioner_.partition(P_)));
    }
  }

  /// One time step, phases in order.
  void step() {
    // 1. neighbours: a new halo, list and matrix pattern when the skin is used up; else the
    //    ghosts follow their owners
    if (rebuildDue()) rebuild();
    if (failed()) return;
    {
      auto t = timer_.time("advection");
      moveToMidpoint();
    }
    {
      auto t = timer_.time("halo");
      disc_.halo().update(P_.x, true);
    }
    // 2. volumes, correction tensors and the Laplacian's rows at the current positions; fixed
    //    particles (Eulerian form) keep those of their first step and only restore the rows
    const bool geometry_moved = s_.advect || !geometry_current_;
    {
      auto t = timer_.time("correction");
      if (geometry_moved) {
        disc_.refresh(P_);
        disc_.laplacianRows(P_, rows_);
        if (separatePoissonRows()) copyRows(rows_, poisson_rows_);  // the pressure's Laplacian, before advection and the mirror
      } else {
        copyRows(poisson_rows_, rows_);  // fluid rows: the Laplacian (wall rows are emptied by the mirror's fold)
      }
      // particles that stay in place carry no momentum: the advection term goes into the
      // velocity rows, linearised about u^n: nu L - u^n . grad
      if (!s_.advect) disc_.addConvection(P_, P_.u, -1.0 / s_.viscosity, rows_);
    }
    // 2b. walls: the fluid's wall distances, the mirror folded into the velocity rows, the
    //     pressure's Neumann rows (a periodic box has no wall work)
    if (disc_.hasWalls()) {
      auto t = timer_.time("walls");
      wallRows(geometry_moved);
    }
    geometry_current_ = true;
    // 3. Helmholtz predictor: (I - theta dt nu L) u* = (I + (1 - theta) dt nu L) u^n - dt/rho grad p^n
    {
      auto t = timer_.time("helmholtz");
      predict();
      checkFinite(ustar_cols_, "Helmholtz", "the predicted velocity u*");
    }
    if (failed()) return;
    // 4. pressure increment: -L dp = -(rho/dt) (div u* - dt/2 tr(grad u^n grad u^n))
    {
      auto t = timer_.time("poisson");
      pressureIncrement();
      checkFinite(dp_cols_, "Poisson", "the pressure increment");
    }
    if (failed()) return;
    // 5. correction: u^{n+1} = u* - dt/rho grad dp, p^{n+1} = p^n + dp
    {
      auto t = timer_.time("projection");
      correct();
    }
    // 6. advection x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2, then shifting
    {
      auto t = timer_.time("advection");
      advect();
      checkPositions();
    }
    if (failed()) return;
    time_ += s_.dt;
    ++steps_;
  }

  Particles<Dim>& particles() { return P_; }
  /// The next step starts with a neighbour rebuild (after a checkpoint, so that a run restarted
  /// from it does exactly what this one does).
  void requestRebuild() { force_rebuild_ = true; }
  std::vector<double> partitionBoxes() const { return partitioner_.hasBoxes() ? partitioner_.boxes() : std::vector<double>(); }
  /// Puts back the state the current step started from (after a failed step), owned particles.
  void restoreStepStart() {
    if (!step_started_) return;
    const auto x = P_.x, u = P_.u;
    const auto p = P_.p, p_old = p_old_;
    const auto x_old = x_old_;
    const auto un = un_;
    Kokkos::parallel_for("Isph::Projection::restore", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) {
        x(i, d) = x_old(i, d);
        u(i, d) = un(i, d);
      }
      p(i) = p_old(i);
    });
  }
  const Discretization<Dim, Kernel>& discretization() const { return disc_; }
  double time() const { return time_; }
  int steps() const { return steps_; }
  int rebuilds() const { return rebuilds_; }
  int repartitions() const { return repartitions_; }
  const IterationCount& helmholtzIterations() const { return helmholtz_its_; }
  const IterationCount& poissonIterations() const { return poisson_its_; }
  bool failed() const { return !failure_.empty(); }
  const std::string& failure() const { return failure_; }
  /// Solves the last Poisson system again from the same right-hand side and zero guess: the
  /// largest difference from the first solution relative to its largest value, and whether the
  /// iteration counts agree (a reproducibility diagnostic; 0 and true on a deterministic build).
  std::pair<double, bool> reproducePoisson() {
    const int n = P_.n_owned;
    ColumnsView again("Isph::Projection::reproduce", n, 1);
    const auto st = sys_.solvePoisson(b_, again);
    if (s_.singular_poisson) removeWeightedMean(Kokkos::subview(again, Kokkos::ALL(), 0));
    const auto first = dp_cols_;
    double d[2] = {0.0, 0.0};
    Kokkos::parallel_reduce("Isph::Projection::reproduceDiff", Policy(0, n), KOKKOS_LAMBDA(int i, double& m) {
      m = Kokkos::Experimental::fmax(m, Kokkos::Experimental::fabs(again(i, 0) - first(i, 0)));
    }, Kokkos::Max<double>(d[0]));
    Kokkos::parallel_reduce("Isph::Projection::reproduceMax", Policy(0, n), KOKKOS_LAMBDA(int i, double& m) {
      m = Kokkos::Experimental::fmax(m, Kokkos::Experimental::fabs(first(i, 0)));
    }, Kokkos::Max<double>(d[1]));
    MPI_Allreduce(MPI_IN_PLACE, d, 2, MPI_DOUBLE, MPI_MAX, comm_);
    return {d[1] > 0.0 ? d[0] / d[1] : d[0], st.iterations == last_poisson_iterations_};
  }
  /// Rows and nonzeros per multigrid level (finest first) of the current hierarchies.
  std::vector<std::pair<double, double>> helmholtzLevels() const { return sys_.helmholtzLevels(); }
  std::vector<std::pair<double, double>> poissonLevels() const { return sys_.poissonLevels(); }
  /// Neighbour pairs of the owned rows, summed over ranks (for the bandwidth model).
  long long globalPairs() const {
    long long p = static_cast<long long>(disc_.neighbors().numPairs());
    MPI_Allreduce(MPI_IN_PLACE, &p, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    return p;
  }

  /// What is left of the divergence constraint after the last projection,
  /// max |div u^{n+1} - dt/2 tr(grad u grad u)| h / |u|_max (a diagnostic).
  double divergenceAfterProjection() const { return divergence_; }

private:
  using Policy = Kokkos::RangePolicy<ExecSpace>;

  /// The list must hold every pair within the support at the step's midpoint positions.
  bool rebuildDue() const {
    if (!s_.advect) return force_rebuild_;  // fixed particles: one list for the whole run
    return force_rebuild_ || s_.rebuild_every_step || 2.0 * (max_displacement_ + 0.5 * s_.dt * max_speed_) >= skin_;
  }

  void moveToMidpoint() {
    const double half_dt = 0.5 * s_.dt;
    const auto x = P_.x, u = P_.u;
    const auto x_old = x_old_, un = un_;
    const auto p = P_.p, p_old = p_old_;
    const int nf = s_.advect ? disc_.numFluid() : 0;  // walls stay where they are
    Kokkos::parallel_for("Isph::Projection::midpoint", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) {
        x_old(i, d) = x(i, d);
        un(i, d) = u(i, d);
        if (i < nf) x(i, d) += half_dt * u(i, d);
      }
      p_old(i) = p(i);
    });
    step_started_ = true;
  }

  void rebuild() {
    ++rebuilds_;
    wrapIntoBox();
    if (ranks_ > 1 && steps_ > 0) {
      if (loadImbalance(comm_, P_.n_owned) > s_.imbalance_threshold) {
        auto t = timer_.time("repartition");
        ++repartitions_;
        migrate(comm_, P_, Kokkos::View<const int*, MemSpace>(partitioner_.partition(P_)));
      } else {
        auto t = timer_.time("migrate");  // particles that crossed into another rank's box
        migrate(comm_, P_, Kokkos::View<const int*, MemSpace>(partitioner_.assign(P_)));
      }
    }
    auto t = timer_.time("neighbors");
    if (force_rebuild_) max_speed_ = maxSpeed();  // equals what the last step computed, if any
    force_rebuild_ = false;
    // room for the half step to the midpoint, whatever the configured skin
    skin_ = s_.advect ? std::max(s_.skin, 1.1 * s_.dt * max_speed_) : s_.skin;
    for (int d = 0; d < Dim; ++d)  // periodic images need the box to hold two cutoffs
      if (box_.periodic[d] && 2.0 * (disc_.kernel().radius() + skin_) > box_.length(d)) {
        fail("neighbors", "particles move " + std::to_string(s_.dt * max_speed_) + " per step: with the kernel support that exceeds half the periodic box (" +
                              std::to_string(0.5 * box_.length(d)) + "); lower time.dt or time.cfl");
        return;
      }
    disc_.setSkin(skin_);
    disc_.rebuild(P_);
    const int n = P_.n_owned;
    const auto pattern = makeMatrixPattern(P_, disc_.neighbors(), rank_);
    allocateWork(n, disc_.neighbors().numPairs());
    const auto x = P_.x;
    const auto coords = coords_;
    const auto x_ref = x_ref_;
    Kokkos::parallel_for("Isph::Projection::reference", Policy(0, n), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) coords(i, d) = x_ref(i, d) = x(i, d);
    });
    NullSpaceTreatment ns;
    if (s_.singular_poisson) {
      ns.kind = s_.null_space == "pin" ? NullSpaceTreatment::Kind::Pin : NullSpaceTreatment::Kind::Shift;
      ns.shift = s_.null_space_shift;
      ns.pin_row = findGid(0);
    }
    sys_.setPattern(pattern, coords_, ns);
    checkNeighborCounts();
    max_displacement_ = 0.0;
    geometry_current_ = false;
  }

  void predict() {
    const int n = P_.n_owned;
    const double dt = s_.dt, theta = s_.theta, dt_rho = s_.dt / s_.density;
    disc_.halo().update(P_.p);
    disc_.gradient(P_, P_.p, grad_);
    sys_.fillHelmholtz(rows_, theta * dt * s_.viscosity);
    const auto u = P_.u;
    const auto un = un_, rhs = rhs_, us = ustar_cols_, au = au_;
    const auto grad = grad_;
    Kokkos::parallel_for("Isph::Projection::un", Policy(0, n), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) us(i, d) = un(i, d) = u(i, d);  // u^n is also the initial guess
    });
    // (I + (1 - theta) c L) u = u + ((1 - theta) / theta) (u - A_H u), with A_H = I - theta c L
    if (theta == 0.0) {  // explicit viscous term, for comparison: u* = u^n + dt nu L u^n - dt/rho grad p^n
      disc_.halo().update(P_.u);
      const auto comp = comp_;
      const double c = dt * s_.viscosity;
      for (int k = 0; k < Dim; ++k) {
        Kokkos::parallel_for("Isph::Projection::component", Policy(0, P_.size()), KOKKOS_LAMBDA(int i) { comp(i) = u(i, k); });
        disc_.laplacian(P_, comp_, div_);
        const auto lap = div_;
        Kokkos::parallel_for("Isph::Projection::explicitViscous", Policy(0, n), KOKKOS_LAMBDA(int i) {
          us(i, k) = un(i, k) + c * lap(i) - dt_rho * grad(i, k);
        });
      }
      return;
    }
    const double r = (1.0 - theta) / theta;
    if (r > 0.0) sys_.applyHelmholtz(un_, au_);
    // fluid rows: + dt g, + dt nu b (the walls' part of L u, at both time levels); wall rows: u = u_w
    const int nf = disc_.numFluid();
    const bool walls = disc_.hasWalls();
    const double c = dt * s_.viscosity;
    const auto known = known_;
    Kokkos::Array<double, 3> g;
    for (int d = 0; d < 3; ++d) g[d] = s_.body_force[d];
    Kokkos::parallel_for("Isph::Projection::helmholtzRhs", Policy(0, n), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d)
        rhs(i, d) = i >= nf ? un(i, d)
                            : un(i, d) + (r > 0.0 ? r * (un(i, d) - au(i, d)) : 0.0) - dt_rho * grad(i, d) + dt * g[d] + (walls ? c * known(i, d) : 0.0);
    });
    record(sys_.solveHelmholtz(rhs_, ustar_cols_), helmholtz_its_, "Helmholtz");
  }

  void pressureIncrement() {
    const int n = P_.n_owned;
    const auto us = ustar_, usc = ustar_cols_;
    Kokkos::parallel_for("Isph::Projection::ustar", Policy(0, n), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) us(i, d) = usc(i, d);
    });
    disc_.halo().update(ustar_);
    disc_.halo().update(P_.u);  // u^n
    const auto gu = grad_u_;
    if (disc_.hasWalls())
      divergenceWithWalls(ustar_, div_);
    else
      disc_.divergence(P_, ustar_, div_);
    disc_.velocityGradient(P_, P_.u, grad_u_);  // for tr(grad u grad u) = sum_ab d_a u_b d_b u_a
    const double scale = -s_.density / s_.dt, half_dt = s_.advect ? 0.5 * s_.dt : 0.0;  // fixed particles: div u^{n+1} = 0 where they are
    const auto div = div_;
    const auto b = b_;
    const auto dp = dp_cols_;
    const int nf = disc_.numFluid();
    Kokkos::parallel_for("Isph::Projection::poissonRhs", Policy(0, n), KOKKOS_LAMBDA(int i) {
      dp(i, 0) = 0.0;
      b(i, 0) = 0.0;  // wall rows: the Neumann extension
      if (i >= nf) return;
      double tr = 0.0;
      for (int a = 0; a < Dim; ++a)
        for (int c = 0; c < Dim; ++c) tr += gu(i, a, c) * gu(i, c, a);
      b(i, 0) = scale * (div(i) - half_dt * tr);
      dp(i, 0) = 0.0;
    });
    // a pinned row turns any inconsistency into a point source there: make b as consistent as
    // the volumes (nearly the left null vector) allow. The shift sends it into the constant.
    if (s_.singular_poisson) removeWeightedMean(Kokkos::subview(b_, Kokkos::ALL(), 0), nf);
    sys_.fillPoisson(separatePoissonRows() ? poisson_rows_ : rows_);
    const auto st = sys_.solvePoisson(b_, dp_cols_);
    last_poisson_iterations_ = st.iterations;
    record(st, poisson_its_, "Poisson");
  }

  void correct() {
    const int n = P_.n_owned;
    const auto dp = dp_;
    const auto dpc = dp_cols_;
    const auto p = P_.p;
    // the constant part of dp (large under the shift treatment) is not pressure: drop it first
    if (s_.singular_poisson) removeWeightedMean(Kokkos::subview(dp_cols_, Kokkos::ALL(), 0));
    Kokkos::parallel_for("Isph::Projection::dp", Policy(0, n), KOKKOS_LAMBDA(int i) {
      dp(i) = dpc(i, 0);
      p(i) += dpc(i, 0);
    });
    disc_.halo().update(dp_);
    disc_.gradient(P_, dp_, grad_);
    const double dt_rho = s_.dt / s_.density;
    const auto u = P_.u;
    const auto us = ustar_cols_;
    const auto grad = grad_;
    const int nf = disc_.numFluid();
    Kokkos::parallel_for("Isph::Projection::correct", Policy(0, nf), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) u(i, d) = us(i, d) - dt_rho * grad(i, d);
    });
    if (s_.singular_poisson) removeWeightedMean(P_.p);  // report pressure with zero mean
    // diagnostic: what is left of the constraint the projection imposed (see the class comment)
    disc_.halo().update(P_.u);
    if (disc_.hasWalls())
      divergenceWithWalls(P_.u, div_);
    else
      disc_.divergence(P_, P_.u, div_);
    double dmax = 0.0;
    const auto div = div_;
    const auto gu = grad_u_;
    const double half_dt = s_.advect ? 0.5 * s_.dt : 0.0;
    Kokkos::parallel_reduce("Isph::Projection::divergence", Policy(0, nf), KOKKOS_LAMBDA(int i, double& m) {
      double tr = 0.0;
      for (int a = 0; a < Dim; ++a)
        for (int c = 0; c < Dim; ++c) tr += gu(i, a, c) * gu(i, c, a);
      m = Kokkos::Experimental::fmax(m, Kokkos::Experimental::fabs(div(i) - half_dt * tr));
    }, Kokkos::Max<double>(dmax));
    MPI_Allreduce(MPI_IN_PLACE, &dmax, 1, MPI_DOUBLE, MPI_MAX, comm_);
    max_speed_ = maxSpeed();
    divergence_ = max_speed_ > 0.0 ? dmax * disc_.kernel().h / max_speed_ : 0.0;
  }

  double maxSpeed() const {
    const auto u = P_.u;
    double m = 0.0;
    Kokkos::parallel_reduce("Isph::Projection::speed", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i, double& a) {
      double s = 0.0;
      for (int d = 0; d < Dim; ++d) s += u(i, d) * u(i, d);
      a = Kokkos::Experimental::fmax(a, s);
    }, Kokkos::Max<double>(m));
    MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return std::sqrt(m);
  }

  void advect() {
    const double half_dt = 0.5 * s_.dt;
    const auto x = P_.x, u = P_.u;
    const auto un = un_, x_ref = x_ref_, x_old = x_old_;
    const int nf = disc_.numFluid();
    if (!s_.advect) return;
    Kokkos::parallel_for("Isph::Projection::advect", Policy(0, nf), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d) x(i, d) = x_old(i, d) + half_dt * (un(i, d) + u(i, d));
    });
    if (s_.shifting > 0.0) {
      disc_.halo().update(P_.x, true);
      shiftParticles(ExecSpace(), disc_.neighborhood(), s_.shifting * s_.speed * s_.dt, shift_);
      // fields follow the shift to first order: phi += dr . grad phi (gradients before the move)
      disc_.halo().update(P_.p);
      disc_.gradient(P_, P_.p, grad_);
      const auto shift = shift_, grad = grad_;
      const auto p = P_.p;
      Kokkos::parallel_for("Isph::Projection::shiftPressure", Policy(0, nf), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) p(i) += shift(i, d) * grad(i, d);
      });
      disc_.velocityGradient(P_, P_.u, grad_u_);  // u's ghosts are current since the projection
      const auto gu = grad_u_;
      Kokkos::parallel_for("Isph::Projection::shiftVelocity", Policy(0, nf), KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < Dim; ++c)
          for (int d = 0; d < Dim; ++d) u(i, c) += shift(i, d) * gu(i, d, c);
      });
      Kokkos::parallel_for("Isph::Projection::shiftMove", Policy(0, nf), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) x(i, d) += shift(i, d);
      });
    }
    double m = 0.0;
    Kokkos::parallel_reduce("Isph::Projection::displacement", Policy(0, nf), KOKKOS_LAMBDA(int i, double& a) {
      double s = 0.0;
      for (int d = 0; d < Dim; ++d) s += (x(i, d) - x_ref(i, d)) * (x(i, d) - x_ref(i, d));
      a = Kokkos::Experimental::fmax(a, s);
    }, Kokkos::Max<double>(m));
    MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_DOUBLE, MPI_MAX, comm_);
    max_displacement_ = std::sqrt(m);
  }

  /// Stops the run (failure_, the same on every rank) if v has a NaN or Inf in an owned row.
  template <class View> void checkFinite(const View& v, const char* phase, const char* what) {
    long long bad = 0;
    const int m = static_cast<int>(v.extent(1));
    Kokkos::parallel_reduce("Isph::Projection::checkFinite", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i, long long& a) {
      for (int c = 0; c < m; ++c)
        if (!Kokkos::Experimental::isfinite(v(i, c))) {
          ++a;
          break;
        }
    }, bad);
    MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    if (bad > 0) fail(phase, "non-finite values in " + std::string(what) + " at " + std::to_string(bad) + " particles");
  }

  /// Positions finite, and no particle further than half a box from where the step began (a
  /// blown-up step), nor outside the box along a non-periodic direction.
  void checkPositions() {
    const auto x = P_.x;
    const auto x_old = x_old_;
    const Box<Dim> box = box_;
    long long bad[2] = {0, 0};
    Kokkos::parallel_reduce("Isph::Projection::checkPositions", Policy(0, disc_.numFluid()), KOKKOS_LAMBDA(int i, long long& a) {
      for (int d = 0; d < Dim; ++d) {
        const double v = x(i, d);
        const bool outside = !box.periodic[d] && (v < box.lo[d] - 0.5 * box.length(d) || v > box.hi[d] + 0.5 * box.length(d));
        if (!Kokkos::Experimental::isfinite(v) || Kokkos::Experimental::fabs(v - x_old(i, d)) > 0.5 * box.length(d) || outside) {
          ++a;
          break;
        }
      }
    }, bad[0]);
    MPI_Allreduce(MPI_IN_PLACE, bad, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    if (bad[0] > 0)
      fail("advection", std::to_string(bad[0]) + " particles left the domain or moved more than half a box in one step (non-finite or blown-up velocity)");
  }

  /// At a rebuild: the fullest neighbourhood against what a uniform lattice would have.
  void checkNeighborCounts() {
    const auto off = disc_.neighbors().offset;
    size_t most = 0;
    Kokkos::parallel_reduce("Isph::Projection::checkNeighbors", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i, size_t& a) {
      const size_t c = off(i + 1) - off(i);
      a = c > a ? c : a;
    }, Kokkos::Max<size_t>(most));
    unsigned long long m = most;
    MPI_Allreduce(MPI_IN_PLACE, &m, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm_);
    long long n = P_.n_owned, total = 0;
    MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    double volume = 1.0;
    for (int d = 0; d < Dim; ++d) volume *= box_.length(d);
    const double rc = disc_.cutoff(), ball = Dim == 2 ? M_PI * rc * rc : 4.0 / 3.0 * M_PI * rc * rc * rc;
    const double expected = ball * static_cast<double>(total) / volume;
    if (m > s_.neighbor_factor * expected + 1)
      fail("neighbors", "a particle has " + std::to_string(m) + " neighbours, " + std::to_string(static_cast<double>(m) / expected) +
                            " times the expected " + std::to_string(static_cast<int>(expected)) + " (particles clustering)");
  }

  void fail(const std::string& phase, const std::string& cause) {
    if (failure_.empty()) failure_ = "step " + std::to_string(steps_ + 1) + ", phase " + phase + ": " + cause;
  }

  void record(const SolveStats& s, IterationCount& count, const char* what) {
    count.add(s);
    if (!s.converged)
      fail(what, std::string(what) + (s.message.empty() ? " solve did not converge (" + std::to_string(s.iterations) + " iterations, achieved tolerance " +
                                                              std::to_string(s.achieved_tolerance) + ")"
                                                        : " solve failed: " + s.message));
  }

  /// f -= sum V f / sum V over the owned fluid particles of all ranks, from the first `n_apply`
  /// owned rows (all by default: a constant shift keeps the walls' Neumann rows satisfied).
  template <class View> void removeWeightedMean(const View& f, int n_apply = -1) {
    const int n = disc_.numFluid();
    const auto V = P_.volume;
    double local[2] = {0.0, 0.0};
    Kokkos::parallel_reduce("Isph::Projection::mean", Policy(0, n), KOKKOS_LAMBDA(int i, double& a) { a += V(i) * f(i); }, local[0]);
    Kokkos::parallel_reduce("Isph::Projection::volume", Policy(0, n), KOKKOS_LAMBDA(int i, double& a) { a += V(i); }, local[1]);
    double global[2];
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, comm_);
    const double mean = global[0] / global[1];
    Kokkos::parallel_for("Isph::Projection::removeMean", Policy(0, n_apply < 0 ? P_.n_owned : n_apply), KOKKOS_LAMBDA(int i) { f(i) -= mean; });
  }

  /// Walls: the velocity rows with the mirror folded in (and its known part), and the pressure
  /// rows with the walls' Neumann extension (both from the geometry: once for fixed particles).
  void wallRows(bool geometry_moved) {
    if (geometry_moved) disc_.wallDistances(P_);
    disc_.halo().update(P_.u);  // the ghost walls' velocities
    disc_.foldWalls(P_, rows_, known_);
    if (geometry_moved) disc_.neumannWallRows(P_, poisson_rows_);
  }

  /// The velocity rows differ from the pressure's Laplacian (mirror, advection).
  bool separatePoissonRows() const { return P_.hasWalls() || !s_.advect; }

  static void copyRows(const ScalarView<MemSpace>& from, const ScalarView<MemSpace>& to) {
    Kokkos::parallel_for("Isph::Projection::copyRows", Kokkos::RangePolicy<ExecSpace>(0, from.extent(0)), KOKKOS_LAMBDA(size_t k) { to(k) = from(k); });
  }

  /// div u on the fluid rows, walls mirrored.
  void divergenceWithWalls(const PointView<Dim, MemSpace>& u, const ScalarView<MemSpace>& div) {
    disc_.velocityGradient(P_, u, grad_aux_);
    const auto ga = grad_aux_;
    Kokkos::parallel_for("Isph::Projection::trace", Policy(0, disc_.numFluid()), KOKKOS_LAMBDA(int i) {
      double t = 0.0;
      for (int d = 0; d < Dim; ++d) t += ga(i, d, d);
      div(i) = t;
    });
  }

  void wrapIntoBox() {
    const Box<Dim> box = box_;
    const auto x = P_.x;
    Kokkos::parallel_for("Isph::Projection::wrap", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i) {
      for (int d = 0; d < Dim; ++d)
        if (box.periodic[d]) {
          const double L = box.length(d);
          double v = x(i, d);
          v -= L * Kokkos::Experimental::floor((v - box.lo[d]) / L);
          x(i, d) = v < box.hi[d] ? v : box.lo[d];
        }
    });
  }

  /// Local index of a global id on this rank, or -1 (a reduction, no host copy of the ids).
  int findGid(GO g) const {
    const auto gid = P_.gid;
    int found = -1;
    Kokkos::parallel_reduce("Isph::Projection::findGid", Policy(0, P_.n_owned), KOKKOS_LAMBDA(int i, int& a) {
      if (gid(i) == g) a = i > a ? i : a;
    }, Kokkos::Max<int>(found));
    return found;
  }

  void allocateWork(int n, size_t pairs) {
    if (static_cast<int>(un_.extent(0)) != n) {
      un_ = ColumnsView("Isph::Projection::un", n, Dim);
      rhs_ = ColumnsView("Isph::Projection::rhs", n, Dim);
      au_ = ColumnsView("Isph::Projection::au", n, Dim);
      ustar_cols_ = ColumnsView("Isph::Projection::ustarCols", n, Dim);
      coords_ = ColumnsView("Isph::Projection::coords", n, Dim);
      b_ = ColumnsView("Isph::Projection::b", n, 1);
      dp_cols_ = ColumnsView("Isph::Projection::dpCols", n, 1);
      grad_ = PointView<Dim, MemSpace>("Isph::Projection::grad", n);
      shift_ = PointView<Dim, MemSpace>("Isph::Projection::shift", n);
      x_ref_ = PointView<Dim, MemSpace>("Isph::Projection::xRef", n);
      x_old_ = PointView<Dim, MemSpace>("Isph::Projection::xOld", n);
      p_old_ = ScalarView<MemSpace>("Isph::Projection::pOld", n);
      div_ = ScalarView<MemSpace>("Isph::Projection::div", n);
      grad_u_ = TensorView<Dim, MemSpace>("Isph::Projection::gradU", n);
    }
    if (static_cast<int>(ustar_.extent(0)) < P_.capacity()) {  // fields with ghosts
      ustar_ = PointView<Dim, MemSpace>("Isph::Projection::ustar", P_.capacity());
      dp_ = ScalarView<MemSpace>("Isph::Projection::dp", P_.capacity());
      comp_ = ScalarView<MemSpace>("Isph::Projection::component", P_.capacity());
    }
    if (rows_.extent(0) != pairs) rows_ = ScalarView<MemSpace>("Isph::Projection::laplacianRows", pairs);
    if (separatePoissonRows() && poisson_rows_.extent(0) != pairs) poisson_rows_ = ScalarView<MemSpace>("Isph::Projection::poissonRows", pairs);
    if (P_.hasWalls()) {
      if (static_cast<int>(known_.extent(0)) != n) {
        known_ = PointView<Dim, MemSpace>("Isph::Projection::wallKnown", n);
        grad_aux_ = TensorView<Dim, MemSpace>("Isph::Projection::gradAux", n);
      }
    }
  }

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  Box<Dim> box_;
  ProjectionSettings s_;
  Particles<Dim> P_;
  Discretization<Dim, Kernel> disc_;
  LinearSystems sys_;
  Partitioner<Dim> partitioner_;
  PhaseTimer& timer_;
  double time_ = 0.0, max_displacement_ = 0.0, divergence_ = 0.0, max_speed_ = 0.0, skin_ = 0.0;
  int steps_ = 0, rebuilds_ = 0, repartitions_ = 0, last_poisson_iterations_ = 0;
  bool force_rebuild_ = true, step_started_ = false;
  bool geometry_current_ = false;  ///< volumes, corrections and pressure rows are those of the current positions
  IterationCount helmholtz_its_, poisson_its_;
  std::string failure_;
  ScalarView<MemSpace> rows_, poisson_rows_, div_, dp_, comp_, p_old_;
  ColumnsView un_, rhs_, au_, ustar_cols_, coords_, b_, dp_cols_;
  PointView<Dim, MemSpace> grad_, shift_, x_ref_, x_old_, ustar_, known_;
  TensorView<Dim, MemSpace> grad_u_, grad_aux_;
};

} // namespace Isph
