// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief What every flow scene shares: the deck's common settings, the solver defaults, error
/// sums against an exact solution, the benchmark section, and runFlow(), which runs a flow case
/// (FlowCases.hpp: periodic exact solutions; WallCases.hpp: walled validation flows) through the
/// projection solver and writes its report.
#include "ReportFiles.hpp"
#include "Scene.hpp"
#include <kernels/FieldSums.hpp>
#include <src/BuildInfo.hpp>
#include <src/Checkpoint.hpp>
#include <src/Deck.hpp>
#include <src/ParticleOutput.hpp>
#include <src/ProjectionSolver.hpp>
#include <src/Stream.hpp>
#include <src/Yaml.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Isph::Detail {
struct FlowFields {  // error sums over owned fluid particles
  double du2 = 0, u2 = 0, dp2 = 0, p = 0, pe = 0, count = 0, ke = 0;
};
using FlowSums = FieldSums<FlowFields>;
} // namespace Isph::Detail

namespace Isph::FlowRun {

using Detail::FlowSums;

struct FlowSettings {
  int resolution, progress_every, output_every, checkpoint_every;
  double perturbation, h_over_dx, skin, viscosity, density, amplitude, time_end, dt, cfl, theta, shifting, imbalance, length;
  std::string kernel, rebuild;
  // benchmark mode (scene bench_3d)
  bool bench = false, quick = false;
  int particles_per_rank = 0, warmup_steps = 0, timed_steps = 0;
  double min_timed_s = 0.0, error_threshold = 0.0, divergence_threshold = 0.0;
  double energy_growth = 2.0, neighbor_factor = 4.0;
  bool advect = true;
  // walls
  std::string wall_distance = "normals", wall_robin = "mirror";
  double wall_min_distance = 0.25;
};

inline void require(bool ok, const std::string& message) {
  if (!ok) throw DeckError(message);
}

inline FlowSettings checkedSettings(const Teuchos::ParameterList& d) {
  FlowSettings s;
  s.resolution = d.isParameter("resolution") ? d.get<int>("resolution") : 16;  // bench_3d: from benchmark.particles_per_rank
  const bool periodic_cube = d.isSublist("domain");  // taylor_green_2d, abc_3d, bench_3d
  s.length = periodic_cube ? d.sublist("domain").get<double>("length") : 1.0;
  require(std::isfinite(s.length) && s.length > 0.0, "domain.length must be > 0");
  s.perturbation = d.isParameter("perturbation") ? d.get<double>("perturbation") : 0.0;
  s.kernel = d.sublist("kernel").get<std::string>("name");
  s.h_over_dx = d.sublist("kernel").get<double>("h_over_dx");
  s.skin = d.sublist("neighbors").get<double>("skin");
  s.rebuild = d.sublist("neighbors").get<std::string>("rebuild");
  s.viscosity = d.sublist("fluid").isParameter("viscosity") ? d.sublist("fluid").get<double>("viscosity") : 1.0;  // cavity_2d: from reynolds
  s.density = d.sublist("fluid").get<double>("density");
  s.amplitude = d.sublist("flow").isParameter("amplitude") ? d.sublist("flow").get<double>("amplitude") : 1.0;
  if (d.isSublist("walls")) {
    s.wall_distance = d.sublist("walls").get<std::string>("distance");
    s.wall_min_distance = d.sublist("walls").get<double>("min_distance");
    s.wall_robin = d.sublist("walls").get<std::string>("robin");
    require(s.wall_robin == "mirror" || s.wall_robin == "boundary_force", "walls.robin must be mirror or boundary_force, got '" + s.wall_robin + "'");
    require(s.wall_distance == "normals" || s.wall_distance == "holmes", "walls.distance must be normals or holmes, got '" + s.wall_distance + "'");
    require(s.wall_min_distance > 0.0 && s.wall_min_distance <= 1.0, "walls.min_distance must be in (0, 1] spacings");
  }
  s.time_end = d.sublist("time").get<double>("end");
  s.dt = d.sublist("time").get<double>("dt");
  s.cfl = d.sublist("time").get<double>("cfl");
  s.theta = d.sublist("time").get<double>("theta");
  s.shifting = d.sublist("shifting").get<double>("coefficient");
  s.advect = d.sublist("particles").get<bool>("move");
  s.imbalance = d.sublist("partition").get<double>("imbalance");
  s.progress_every = d.sublist("progress").get<int>("every");
  s.output_every = d.sublist("output").get<int>("every");
  s.checkpoint_every = d.sublist("checkpoint").get<int>("every");
  require(s.checkpoint_every >= 0, "checkpoint.every must be >= 0");
  s.energy_growth = d.sublist("checks").get<double>("energy_growth");
  s.neighbor_factor = d.sublist("checks").get<double>("neighbor_factor");
  require(s.energy_growth > 1.0, "checks.energy_growth must be > 1");
  require(s.neighbor_factor > 1.0, "checks.neighbor_factor must be > 1");
  require(s.resolution >= 8, "resolution must be at least 8 particles per side, got " + std::to_string(s.resolution));
  require(s.perturbation >= 0.0 && s.perturbation <= 0.5, "perturbation must be in [0, 0.5] spacings");
  require(s.kernel == "wendland_c2" || s.kernel == "wendland_c4", "kernel.name must be wendland_c2 or wendland_c4, got '" + s.kernel + "'");
  require(s.h_over_dx >= 1.0 && s.h_over_dx <= 4.0, "kernel.h_over_dx must be in [1, 4] spacings");
  require(s.skin >= 0.0, "neighbors.skin must be >= 0 spacings");
  require(s.rebuild == "skin" || s.rebuild == "every_step", "neighbors.rebuild must be skin or every_step, got '" + s.rebuild + "'");
  require(s.rebuild == "every_step" || s.skin > 0.0, "neighbors.rebuild: skin needs neighbors.skin > 0");
  require(s.viscosity > 0.0, "fluid.viscosity must be > 0");
  require(s.density > 0.0, "fluid.density must be > 0");
  require(std::isfinite(s.amplitude) && s.amplitude > 0.0, "flow.amplitude must be > 0");
  require(s.time_end > 0.0, "time.end must be > 0");
  require(s.dt >= 0.0, "time.dt must be >= 0 (0: from time.cfl)");
  require(s.dt > 0.0 || s.cfl > 0.0, "time.cfl must be > 0 when time.dt is 0");
  require(s.theta == 0.0 || (s.theta >= 0.5 && s.theta <= 1.0),
          "time.theta must be 0 (explicit viscous term) or in [0.5, 1] (1/2: Crank-Nicolson, 1: backward Euler)");
  require(s.shifting >= 0.0 && s.shifting <= 0.5, "shifting.coefficient must be in [0, 0.5]");
  require(s.imbalance >= 1.0, "partition.imbalance must be >= 1");
  require(s.progress_every >= 0 && s.output_every >= 0, "progress.every and output.every must be >= 0");
  if (d.isSublist("benchmark")) {
    const auto& b = d.sublist("benchmark");
    s.bench = true;
    s.quick = b.get<bool>("quick");
    s.particles_per_rank = b.get<int>("particles_per_rank");
    s.warmup_steps = b.get<int>("warmup_steps");
    s.timed_steps = s.quick ? b.get<int>("quick_timed_steps") : b.get<int>("timed_steps");
    s.min_timed_s = s.quick ? b.get<double>("quick_min_timed_seconds") : b.get<double>("min_timed_seconds");
    s.error_threshold = b.get<double>("error_threshold");
    s.divergence_threshold = b.get<double>("divergence_threshold");
    require(s.particles_per_rank >= 1000, "benchmark.particles_per_rank must be at least 1000");
    require(s.warmup_steps >= 1 && s.timed_steps >= 1, "benchmark.warmup_steps and the timed steps must be at least 1");
    require(s.min_timed_s >= 0.0 && s.error_threshold > 0.0 && s.divergence_threshold > 0.0, "benchmark thresholds must be positive");
  }
  const double cutoff = (2.0 * s.h_over_dx + s.skin) / s.resolution;  // in box lengths
  require(!periodic_cube || 2.0 * cutoff <= 1.0, "kernel support plus skin must not exceed half the periodic box: raise resolution");
  return s;
}

inline Teuchos::ParameterList solverDefaults(const std::string& solver) {
  Teuchos::ParameterList p;
  p.set("solver", solver, "GMRES or CG (CG only for symmetric matrices)");
  p.sublist("preconditioner").set("reuse", std::string("keep"),
                                  "while the graph is unchanged: keep (the last hierarchy), refresh (MueLu reuse: type; needs a pattern with no exact zeros, i.e. no skin), or rebuild");
  Teuchos::ParameterList& b = p.sublist("Belos");
  b.set("Convergence Tolerance", 1e-10);
  b.set("Maximum Iterations", 500);
  b.set("Num Blocks", 100);
  b.set("Implicit Residual Scaling", std::string("Norm of RHS"));
  b.set("Explicit Residual Scaling", std::string("Norm of RHS"));
  Teuchos::ParameterList& m = p.sublist("MueLu");
  m.set("verbosity", std::string("none"));
  m.set("multigrid algorithm", std::string("sa"));
  m.set("coarse: type", std::string("KLU2"));
  m.set("coarse: max size", 500);
  m.set("smoother: type", std::string("RELAXATION"));
  m.sublist("smoother: params").set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
  m.set("reuse: type", std::string("RP"));
  return p;
}

/// The keys every flow scene has (time, kernel, neighbours, fluid, shifting, partition, output,
/// checkpoints, checks, solvers).
inline void commonParameters(Teuchos::ParameterList& p, double viscosity, double time_end, int resolution, const std::string& resolution_doc) {
  p.set("resolution", resolution, resolution_doc);
  p.sublist("kernel").set("name", std::string("wendland_c2"), "wendland_c2 or wendland_c4");
  p.sublist("kernel").set("h_over_dx", 1.5, "smoothing length h in spacings (support 2h)");
  p.sublist("neighbors").set("skin", 0.5, "extra search radius, in spacings; the list is rebuilt when a particle has moved skin/2");
  p.sublist("neighbors").set("rebuild", std::string("skin"), "skin or every_step");
  p.sublist("fluid").set("viscosity", viscosity, "kinematic viscosity nu (length^2/time)");
  p.sublist("fluid").set("density", 1.0, "density rho (mass/length^d)");
  p.sublist("time").set("end", time_end, "final time");
  p.sublist("time").set("dt", 0.0, "time step; 0: from time.cfl");
  p.sublist("time").set("cfl", 0.25, "dt = cfl dx / U when time.dt is 0 (U: the scene's velocity scale)");
  p.sublist("time").set("theta", 0.5, "theta of the viscous term: 1/2 Crank-Nicolson, 1 backward Euler, 0 explicit (for comparison)");
  p.sublist("shifting").set("coefficient", 0.0, "Xu et al. particle shifting coefficient C (0: off; 0.01 to 0.1 typical)");
  p.sublist("particles").set("move", true, "true: Lagrangian advection; false: particles stay on their lattice (only for Stokes flow, which has no advection term)");
  p.sublist("partition").set("imbalance", 1.2, "repartition with Zoltan2 when max/mean particles per rank exceeds this");
  p.sublist("progress").set("every", 10, "a progress line on stderr every this many steps (0: none)");
  p.sublist("output").set("every", 0, "HDF5 + XDMF particle output every this many steps (0: none; needs --output)");
  p.sublist("checkpoint").set("every", 0, "a restartable checkpoint DIR/checkpoint.h5 every this many steps (0: none; needs --output)");
  p.sublist("checks").set("energy_growth", 2.0, "stop when the kinetic energy exceeds this times its scale (decaying flows: the initial energy; driven flows: U^2/2)");
  p.sublist("checks").set("neighbor_factor", 4.0, "stop when a particle has this many times the neighbours of a uniform lattice");
  p.sublist("solver").set("helmholtz", solverDefaults("GMRES"), "Helmholtz predictor: solver, preconditioner.reuse, Belos, MueLu");
  Teuchos::ParameterList poisson = solverDefaults("GMRES");
  poisson.set("null_space", std::string("pin"), "constants in the null space (periodic, or walls with Neumann pressure): pin (one row dp = 0) or shift (diagonal += null_space_shift |diagonal|)");
  poisson.set("null_space_shift", 1e-8, "relative diagonal shift for null_space: shift");
  p.sublist("solver").set("poisson", poisson, "pressure-increment Poisson: solver, preconditioner.reuse, null_space, Belos, MueLu");
}

/// Solver keys every flow scene checks; throws DeckError.
inline void checkSolverKeys(const Teuchos::ParameterList& deck) {
  for (const char* sys : {"helmholtz", "poisson"}) {
    const auto& p = deck.sublist("solver").sublist(sys);
    const std::string solver = p.get<std::string>("solver"), reuse = p.sublist("preconditioner").get<std::string>("reuse");
    require(solver == "GMRES" || solver == "CG", std::string("solver.") + sys + ".solver must be GMRES or CG, got '" + solver + "'");
    require(reuse == "refresh" || reuse == "keep" || reuse == "rebuild",
            std::string("solver.") + sys + ".preconditioner.reuse must be refresh, keep or rebuild, got '" + reuse + "'");
  }
  const auto& pp = deck.sublist("solver").sublist("poisson");
  const std::string ns = pp.get<std::string>("null_space");
  require(ns == "shift" || ns == "pin", "solver.poisson.null_space must be shift or pin, got '" + ns + "'");
  const double shift = pp.get<double>("null_space_shift");
  require(shift > 0.0 && shift < 1e-3, "solver.poisson.null_space_shift must be in (0, 1e-3)");
}

/// Error sums of the owned fluid particles against an exact solution `flow` (velocity(x, t, u), pressure(x, t)).
template <int Dim, class Flow> FlowSums flowSums(MPI_Comm comm, const Particles<Dim>& P, const Flow& flow, double t) {
  FlowSums out;
  const auto x = P.x, u = P.u;
  const auto p = P.p, V = P.volume;
  const auto kind = P.kind;
  Kokkos::parallel_reduce("Isph::Flow::errors", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, FlowSums& a) {
    if (kind(i) != 0) return;
    double xi[Dim], ue[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
    flow.velocity(xi, t, ue);
    const double pe = flow.pressure(xi, t);
    for (int d = 0; d < Dim; ++d) {
      a.du2 += (u(i, d) - ue[d]) * (u(i, d) - ue[d]);
      a.u2 += ue[d] * ue[d];
      a.ke += 0.5 * u(i, d) * u(i, d);  // times |box| / N below: equal weights, so the check cannot see volumes change
    }
    a.p += p(i);
    a.pe += pe;
    a.count += 1.0;
  }, Kokkos::Sum<FlowSums>(out));
  MPI_Allreduce(MPI_IN_PLACE, &out, FlowSums::n, MPI_DOUBLE, MPI_SUM, comm);
  return out;
}

struct FlowErrors {
  double velocity_rms, velocity_max, pressure_rms, velocity_rms_relative, kinetic_energy;
};

template <int Dim, class Flow> FlowErrors flowErrors(MPI_Comm comm, const Particles<Dim>& P, const Flow& flow, double t) {
  const FlowSums s = flowSums(comm, P, flow, t);
  const double p_mean = s.p / s.count, pe_mean = s.pe / s.count;
  double dp2 = 0.0, dumax = 0.0;
  const auto x = P.x, u = P.u;
  const auto p = P.p;
  const auto kind = P.kind;
  Kokkos::parallel_reduce("Isph::Flow::pressureError", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, double& a) {
    if (kind(i) != 0) return;
    double xi[Dim];
    for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
    const double e = (p(i) - p_mean) - (flow.pressure(xi, t) - pe_mean);
    a += e * e;
  }, dp2);
  Kokkos::parallel_reduce("Isph::Flow::velocityMax", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, double& a) {
    if (kind(i) != 0) return;
    double xi[Dim], ue[Dim], e2 = 0.0;
    for (int d = 0; d < Dim; ++d) xi[d] = x(i, d);
    flow.velocity(xi, t, ue);
    for (int d = 0; d < Dim; ++d) e2 += (u(i, d) - ue[d]) * (u(i, d) - ue[d]);
    a = Kokkos::Experimental::fmax(a, e2);
  }, Kokkos::Max<double>(dumax));
  MPI_Allreduce(MPI_IN_PLACE, &dp2, 1, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &dumax, 1, MPI_DOUBLE, MPI_MAX, comm);
  const double rms = std::sqrt(s.du2 / s.count);
  return {rms, std::sqrt(dumax), std::sqrt(dp2 / s.count), rms / std::sqrt(s.u2 / s.count), s.ke / s.count};
}

/// Mean kinetic energy per unit mass of the fluid particles (equal weights) and whether it and the pressure are finite.
template <int Dim> std::pair<double, bool> fluidHealth(MPI_Comm comm, const Particles<Dim>& P) {
  FlowSums out;
  const auto u = P.u;
  const auto p = P.p;
  const auto kind = P.kind;
  Kokkos::parallel_reduce("Isph::Flow::health", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, FlowSums& a) {
    if (kind(i) != 0) return;
    for (int d = 0; d < Dim; ++d) a.ke += 0.5 * u(i, d) * u(i, d);
    a.p += p(i);
    a.count += 1.0;
  }, Kokkos::Sum<FlowSums>(out));
  MPI_Allreduce(MPI_IN_PLACE, &out, FlowSums::n, MPI_DOUBLE, MPI_SUM, comm);
  return {out.ke / out.count, std::isfinite(out.ke) && std::isfinite(out.p)};
}

/// The benchmark section of the report (HPCG-like): FOM over the timed steps, phase shares,
/// solver figures, memory, a bandwidth model against a measured STREAM triad, and VALID or
/// INVALID with every check. Returns whether all checks passed.
template <class Solver>
bool benchmarkSection(MPI_Comm comm, YamlNode& r, const FlowSettings& s, Solver& solver, const FlowErrors& err, long long n_total, double timed_s,
                      double warmup_s, double t_start, const std::vector<PhaseTimer::Stats>& phases, const std::vector<std::string>& names) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  YamlNode& b = r["benchmark"];
  const double fom = timed_s > 0 ? static_cast<double>(n_total) * s.timed_steps / timed_s : 0.0;
  b["fom"]["particle_steps_per_s"] = fom;
  b["fom"]["per_rank"] = fom / ranks;
  b["fom"]["per_node"] = fom;  // one node here; on clusters: FOM / nodes
  b["fom"]["definition"] = "global particles x timed steps / benchmark.time.timed_s (the timed steps only; no setup, I/O or warm-up)";
  b["time"]["timed_s"] = timed_s;
  b["time"]["warmup_s"] = warmup_s;
  b["time"]["setup_s"] = MPI_Wtime() - t_start - timed_s - warmup_s;
  b["problem"]["particles_global"] = n_total;
  b["problem"]["particles_per_rank_requested"] = s.particles_per_rank;
  b["problem"]["particles_per_rank_mean"] = static_cast<double>(n_total) / ranks;
  b["problem"]["resolution"] = s.resolution;
  b["problem"]["warmup_steps"] = s.warmup_steps;
  b["problem"]["timed_steps"] = s.timed_steps;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    YamlNode& ph = b["phases"][names[k]];
    ph["min_s"] = phases[k].min;
    ph["mean_s"] = phases[k].mean;
    ph["max_s"] = phases[k].max;
    ph["fraction_of_step"] = timed_s > 0 ? phases[k].mean / timed_s : 0.0;
  }
  // memory high-water mark, max over ranks
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  double rss = static_cast<double>(ru.ru_maxrss) * 1024.0, rss_max = 0.0, rss_sum = 0.0;
  MPI_Allreduce(&rss, &rss_max, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&rss, &rss_sum, 1, MPI_DOUBLE, MPI_SUM, comm);
  b["memory"]["high_water_bytes_max_rank"] = rss_max;
  b["memory"]["high_water_bytes_per_particle"] = rss_sum / n_total;
  // bandwidth: bytes that must move per phase (README, "Bandwidth model"), against STREAM
  const double stream = streamTriad(comm);
  const double pairs = static_cast<double>(solver.globalPairs()), n = static_cast<double>(n_total), dim = 3.0;
  const double pair_pass = pairs * (4.0 + 8.0 + 8.0 * dim) + n * 8.0;           // index, volume, position per pair; offsets
  const double spmv = pairs * (8.0 + 4.0) + n * (8.0 + 8.0 + 8.0);               // values, columns; row map, x, y
  const auto& hi = solver.helmholtzIterations();
  const auto& pi = solver.poissonIterations();
  // one V-cycle: symmetric Gauss-Seidel before and after (4 passes over A) and the residual
  // (1 SpMV) on every level but the coarsest (a direct solve); transfers are not counted
  auto vcycle = [](const std::vector<std::pair<double, double>>& lv) {
    double b = 0.0;
    for (std::size_t l = 0; l + 1 < lv.size(); ++l) b += 5.0 * (12.0 * lv[l].second + 24.0 * lv[l].first);
    return b;
  };
  const auto h_levels = solver.helmholtzLevels(), p_levels = solver.poissonLevels();
  const double per_step_helmholtz = hi.mean() * dim * (spmv + 60.0 * 8.0 * n + vcycle(h_levels));  // per column
  const double per_step_poisson = pi.mean() * (spmv + 60.0 * 8.0 * n + vcycle(p_levels));
  for (std::size_t l = 0; l < p_levels.size(); ++l) {
    YamlNode& lv = b["solver"]["poisson_levels"][std::to_string(l)];
    lv["rows"] = p_levels[l].first;
    lv["nonzeros"] = p_levels[l].second;
  }
  struct Model { const char* phase; double bytes_per_step; const char* note; };
  const Model model[] = {{"correction", 6.0 * pair_pass + n * 8.0 * 21.0, "V, G, two L passes, Laplacian rows (two passes): 6 pair sweeps"},
                         {"helmholtz", per_step_helmholtz, "per iteration: SpMV, Krylov orthogonalisation, V-cycle (levels' nonzeros)"},
                         {"poisson", per_step_poisson, "per iteration: SpMV, Krylov orthogonalisation, V-cycle (levels' nonzeros)"}};
  b["bandwidth"]["stream_triad_bytes_per_s"] = stream;
  for (const auto& m : model) {
    std::size_t k = 0;
    while (k < names.size() && names[k] != m.phase) ++k;
    const double t = k < names.size() ? phases[k].max / s.timed_steps : 0.0;
    YamlNode& bw = b["bandwidth"]["phases"][m.phase];
    bw["bytes_per_particle_step"] = m.bytes_per_step / n;
    bw["effective_bytes_per_s"] = t > 0 ? m.bytes_per_step / t : 0.0;
    bw["fraction_of_stream"] = t > 0 ? m.bytes_per_step / t / stream : 0.0;
    bw["model"] = m.note;
  }
  b["solver"]["helmholtz_iterations_mean"] = hi.mean();
  b["solver"]["poisson_iterations_mean"] = pi.mean();
  b["solver"]["preconditioner_setup_s"] = hi.setup_s + pi.setup_s;
  b["solver"]["solve_s"] = hi.solve_s + pi.solve_s;
  // the checks
  const auto [repro_diff, repro_iters] = solver.reproducePoisson();
  const bool error_ok = err.velocity_rms_relative < s.error_threshold;
  const bool converged_ok = !solver.failed();
  const bool divergence_ok = solver.divergenceAfterProjection() < s.divergence_threshold;
  const bool duration_ok = timed_s >= s.min_timed_s;
  const bool repro_ok = repro_diff <= 1e-12 && repro_iters;
  YamlNode& c = b["checks"];
  auto put = [&](const char* name, bool ok, const std::string& detail) {
    c[name]["result"] = ok ? "PASSED" : "FAILED";
    c[name]["detail"] = detail;
  };
  char buf[200];
  std::snprintf(buf, sizeof buf, "velocity_rms_relative %.3e < %.3e", err.velocity_rms_relative, s.error_threshold);
  put("verification_error", error_ok, buf);
  put("solves_converged", converged_ok, converged_ok ? "every Helmholtz and Poisson solve converged" : solver.failure());
  std::snprintf(buf, sizeof buf, "max |div u| h / |u|max = %.3e < %.3e", solver.divergenceAfterProjection(), s.divergence_threshold);
  put("divergence_after_projection", divergence_ok, buf);
  std::snprintf(buf, sizeof buf, "timed %.2f s >= %.2f s (%s)", timed_s, s.min_timed_s, s.quick ? "quick setting" : "official setting");
  put("minimum_timed_duration", duration_ok, buf);
  std::snprintf(buf, sizeof buf, "last Poisson solve repeated: relative difference %.2e, same iterations: %s", repro_diff, repro_iters ? "yes" : "no");
  put("reproducible", repro_ok, buf);
  const bool valid = error_ok && converged_ok && divergence_ok && duration_ok && repro_ok;
  b["result"] = valid ? "VALID" : "INVALID";
  b["setting"] = s.quick ? "quick (valid for testing, not for ranking machines)" : "official";
  return valid;
}

/// Runs a flow case through the projection solver: setup or restart, the step loop with its
/// checks, checkpoints and output, and the report. `Case` (FlowCases.hpp) gives the geometry,
/// the initial state, the body force and walls, and the error against its reference.
template <class Case, class Kernel>
int runFlow(MPI_Comm comm, const std::string& scene, const FlowSettings& settings, const Teuchos::ParameterList& deck, const RunOptions& options,
            Case& flow) {
  constexpr int Dim = Case::dim;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const double t_start = MPI_Wtime();
  const FlowSettings& s = settings;
  const double L = flow.length(), dx = flow.spacing();
  const Box<Dim> box = flow.box();
  const Kernel w(s.h_over_dx * dx);
  const double dt_wanted = s.dt > 0.0 ? s.dt : s.cfl * dx / flow.speed();
  const int steps = s.bench ? s.warmup_steps + s.timed_steps : std::max(1, static_cast<int>(std::ceil(s.time_end / dt_wanted - 1e-9)));
  const double dt = s.bench ? dt_wanted : s.time_end / steps;  // land exactly on time.end

  std::vector<std::string> phase_names = projectionPhases();
  phase_names.push_back("checkpoint");
  PhaseTimer timer(phase_names);
  require(s.checkpoint_every == 0 || !options.output_dir.empty(), "checkpoint.every > 0 needs --output DIR");
  if (!options.output_dir.empty()) makeOutputDirectory(comm, options.output_dir);
  RestartPoint restart;
  Particles<Dim> P;
  double ke_restart = 0.0;
  if (!options.restart.empty()) {  // resume: the particles, the step, the time and the partition
    CheckpointData data;
    CheckpointHeader h;
    try {
      h = readCheckpointFile(comm, options.restart, data);
    } catch (const std::exception& e) {
      throw DeckError(std::string("--restart: ") + e.what());
    }
    require(h.dimension == Dim, "--restart: the checkpoint is " + std::to_string(h.dimension) + "D, the scene " + std::to_string(Dim) + "D");
    require(std::abs(h.dt - dt) <= 1e-14 * dt, "--restart: the checkpoint's time step " + std::to_string(h.dt) + " differs from the deck's " +
                                                   std::to_string(dt) + " (same time.end, time.dt/time.cfl and resolution needed)");
    require(h.step < steps, "--restart: the checkpoint is at step " + std::to_string(h.step) + ", the run has " + std::to_string(steps));
    P = particlesFromCheckpoint<Dim>(data, rank);
    restart.step = h.step;
    restart.time = h.time;
    restart.boxes = h.boxes;
    ke_restart = h.kinetic_energy_initial;
  } else {
    P = flow.particles(comm);
    flow.initialize(P);
  }
  ProjectionSettings ps;
  ps.dt = dt;
  ps.theta = s.theta;
  ps.viscosity = s.viscosity;
  ps.density = s.density;
  ps.skin = s.skin * dx;
  ps.rebuild_every_step = s.rebuild == "every_step";
  ps.imbalance_threshold = s.imbalance;
  ps.shifting = s.shifting;
  ps.advect = s.advect;
  ps.speed = flow.speed();
  ps.neighbor_factor = s.neighbor_factor;
  ps.singular_poisson = true;  // periodic, or walls with homogeneous Neumann: constants are in the null space
  ps.wall_distance = s.wall_distance == "holmes" ? WallDistanceMethod::Holmes : WallDistanceMethod::Normals;
  ps.wall_min_distance = s.wall_min_distance * dx;
  ps.wall_robin = s.wall_robin;
  flow.configure(ps);
  ps.null_space = deck.sublist("solver").sublist("poisson").get<std::string>("null_space");
  ps.null_space_shift = deck.sublist("solver").sublist("poisson").get<double>("null_space_shift");
  const Teuchos::ParameterList& sol = deck.sublist("solver");
  ProjectionSolver<Dim, Kernel> solver(comm, box, w, ps, sol.sublist("helmholtz"), sol.sublist("poisson"), std::move(P), timer, restart);
  std::unique_ptr<ParticleOutput<Dim>> output;
  if (s.output_every > 0) {
    require(!options.output_dir.empty(), "output.every > 0 needs --output DIR");
    output = std::make_unique<ParticleOutput<Dim>>(comm, options.output_dir);
    auto t = timer.time("output");
    output->write(solver.particles(), 0, 0.0);
  }

  // the step loop
  const double dt_explicit = 0.125 * w.h * w.h / s.viscosity;
  double ke_previous = fluidHealth(comm, solver.particles()).first;
  const double ke_initial = options.restart.empty() ? ke_previous : ke_restart;
  const double ke_bound = s.energy_growth * flow.energyScale(ke_initial);  // decaying flows: their initial energy
  auto checkpoint = [&](const std::string& name, int back) {  // back: steps to undo (a completed bad step)
    CheckpointHeader h;
    h.dimension = Dim;
    h.step = solver.steps() - back;
    h.time = solver.time() - back * dt;
    h.dt = dt;
    h.kinetic_energy_initial = ke_initial;
    h.boxes = solver.partitionBoxes();
    writeCheckpointFile(comm, options.output_dir + "/" + name, h, checkpointData(solver.particles()));
  };
  bool ke_monotone = true, finite = true;
  std::string energy_failure;
  const double loop_start = MPI_Wtime();
  double timed_start = loop_start, warmup_s = 0.0;
  for (int n = solver.steps() + 1; n <= steps && !solver.failed(); ++n) {
    if (s.bench && n == s.warmup_steps + 1) {  // the figure of merit counts the timed steps only
      warmup_s = MPI_Wtime() - loop_start;
      timer.reset();
      timed_start = MPI_Wtime();
    }
    solver.step();
    {
      auto t = timer.time("diagnostics");
      const auto [ke, ok] = fluidHealth(comm, solver.particles());  // mean kinetic energy per unit mass
      finite = ok;
      ke_monotone = ke_monotone && ke <= ke_previous * (1.0 + 1e-12);
      ke_previous = ke;
      if (!finite) energy_failure = "step " + std::to_string(n) + ", phase diagnostics: non-finite kinetic energy or pressure";
      else if (ke > ke_bound)
        energy_failure = "step " + std::to_string(n) + ", phase diagnostics: kinetic energy grew to " + std::to_string(ke / flow.energyScale(ke_initial)) +
                         " times " + flow.energyScaleName() + " (checks.energy_growth = " + std::to_string(s.energy_growth) + ")";
      else
        flow.observe(comm, solver.particles(), solver.time());
    }
    if (!energy_failure.empty()) break;
    if (s.checkpoint_every > 0 && !solver.failed() && energy_failure.empty() && (n % s.checkpoint_every == 0 || n == steps)) {
      auto t = timer.time("checkpoint");
      checkpoint("checkpoint.h5", 0);
      solver.requestRebuild();  // a run restarted from here starts with a rebuild: so does this one
    }
    if (output && (n % s.output_every == 0 || n == steps)) {
      auto t = timer.time("output");
      output->write(solver.particles(), n, solver.time());
    }
    if (rank == 0 && s.progress_every > 0 && (n % s.progress_every == 0 || n == steps)) {
      const double el = MPI_Wtime() - loop_start;
      std::fprintf(stderr, "isph %s: step %d/%d t=%.4g elapsed %.1fs ETA %.1fs | helmholtz %d it, poisson %d it\n", scene.c_str(), n, steps,
                   solver.time(), el, el / n * (steps - n), solver.helmholtzIterations().max, solver.poissonIterations().max);
    }
  }
  const double loop_s = MPI_Wtime() - loop_start, timed_s = MPI_Wtime() - timed_start;
  if ((solver.failed() || !energy_failure.empty()) && !options.output_dir.empty()) {  // the last good state, for a look or a restart
    solver.restoreStepStart();
    checkpoint("last_good.h5", solver.failed() ? 0 : 1);
  }
  const FlowErrors err = flow.errors(comm, solver.particles(), solver.time());
  long long counts[2] = {solver.particles().n_owned, solver.discretization().numFluid()};
  MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_LONG_LONG, MPI_SUM, comm);
  const long long n_total = counts[0];
  const auto phases = timer.reduce(comm);
  const double total_s = MPI_Wtime() - t_start;

  const bool converged = !solver.failed() && energy_failure.empty();
  const std::string failure = solver.failed() ? solver.failure() : energy_failure;
  const bool complete = solver.steps() == steps;
  YamlNode report;
  YamlNode& r = report["isph"];
  r["scene"] = scene;
  r["dimension"] = Dim;
  r["particles"] = n_total;
  if (counts[1] != n_total) {
    r["fluid_particles"] = counts[1];
    r["wall_particles"] = n_total - counts[1];
  }
  r["ranks"] = ranks;
  r["threads"] = Kokkos::DefaultExecutionSpace().concurrency();
  r["resolution"] = s.resolution;
  r["steps"] = solver.steps();
  r["dt"] = dt;
  r["dt_over_explicit_viscous_limit"] = dt / dt_explicit;
  r["cfl"] = dt * flow.speed() / dx;
  r["time_end"] = solver.time();
  r["reynolds"] = flow.reynolds();
  r["domain_length"] = L;
  YamlNode& e = r["error"];
  e["velocity_rms"] = err.velocity_rms;
  e["velocity_max"] = err.velocity_max;
  e["pressure_rms"] = err.pressure_rms;
  e["velocity_rms_relative"] = err.velocity_rms_relative;
  e["reference"] = flow.reference();
  flow.report(e, comm, solver.particles(), solver.time());
  r["energy"]["initial"] = ke_initial;
  r["energy"]["final"] = fluidHealth(comm, solver.particles()).first;
  if (flow.decaying()) r["energy"]["monotone_decay"] = ke_monotone;
  r["divergence_after_projection"] = solver.divergenceAfterProjection();
  YamlNode& tm = r["time"];
  tm["total_s"] = total_s;
  tm["step_loop_s"] = loop_s;
  for (std::size_t k = 0; k < phases.size(); ++k) {
    YamlNode& ph = tm["phases"][timer.names()[k]];
    ph["min"] = phases[k].min;
    ph["mean"] = phases[k].mean;
    ph["max"] = phases[k].max;
  }
  for (auto [name, its] : {std::pair<const char*, const IterationCount*>{"helmholtz", &solver.helmholtzIterations()},
                           {"poisson", &solver.poissonIterations()}}) {
    YamlNode& sv = r["solver"][name];
    sv["iterations"]["min"] = its->count ? its->min : 0;
    sv["iterations"]["mean"] = its->mean();
    sv["iterations"]["max"] = its->max;
    sv["preconditioner_setup_s"] = its->setup_s;
    sv["solve_s"] = its->solve_s;
  }
  r["neighbors"]["rebuilds"] = solver.rebuilds();
  r["neighbors"]["repartitions"] = solver.repartitions();
  if (!s.bench) {
    r["fom"]["particle_steps_per_s"] = loop_s > 0 ? static_cast<double>(n_total) * solver.steps() / loop_s : 0.0;
    r["fom"]["definition"] = "particles x steps / time.step_loop_s";
  }
  BuildInfo::describe(r["build"], ranks);
  r["checks"]["healthy"] = converged ? "PASSED" : "FAILED";
  r["checks"]["fields_finite"] = finite ? "PASSED" : "FAILED";
  r["checks"]["all_steps_run"] = complete ? "PASSED" : "FAILED";
  bool valid = converged && finite && complete;
  if (s.bench) valid = benchmarkSection(comm, r, s, solver, err, n_total, timed_s, warmup_s, t_start, phases, timer.names()) && valid;
  r["valid"] = valid;
  if (!(converged && finite && complete)) r["failure"] = converged ? (finite ? "run stopped early" : "non-finite fields") : failure;

  if (rank == 0) {
    if (!(converged && finite && complete))
      std::fprintf(stderr, "isph %s: FAILED: %s\n", scene.c_str(), converged ? "non-finite fields" : failure.c_str());
    std::fprintf(stderr, "isph %s: %lld particles, %d steps, velocity error %.3e (relative %.3e), %.2f s\n", scene.c_str(), n_total, solver.steps(),
                 err.velocity_rms, err.velocity_rms_relative, total_s);
    if (s.bench)
      std::fprintf(stderr, "isph %s: FOM %.4g particle-steps/s over %d timed steps (%.2f s): %s\n", scene.c_str(),
                   static_cast<double>(n_total) * s.timed_steps / timed_s, s.timed_steps, timed_s, valid ? "VALID" : "INVALID");
    publishReport(options, report, deck);
  }
  return valid ? 0 : 1;
}


} // namespace Isph::FlowRun
