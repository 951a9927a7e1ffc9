// SPDX-License-Identifier: BSD-3-Clause
#include "FlowReport.hpp"
#include <Kokkos_Core.hpp>
#include <src/BuildInfo.hpp>

namespace Isph {

void phaseTable(YamlNode& node, const std::vector<std::string>& names, const std::vector<PhaseTimer::Stats>& phases) {
  for (std::size_t k = 0; k < phases.size(); ++k) {
    YamlNode& ph = node[names[k]];
    ph["min"] = phases[k].min;
    ph["mean"] = phases[k].mean;
    ph["max"] = phases[k].max;
  }
}

void reportHeader(YamlNode& r, const RunSummary& s) {
  r["scene"] = s.scene;
  r["dimension"] = s.dimension;
  r["particles"] = s.particles;
  if (s.fluid_particles != s.particles) {
    r["fluid_particles"] = s.fluid_particles;
    r["wall_particles"] = s.particles - s.fluid_particles;
  }
  r["ranks"] = s.ranks;
  r["threads"] = Kokkos::DefaultExecutionSpace().concurrency();
  r["resolution"] = s.resolution;
  r["operators"] = s.mls_order > 0 ? "mls" + std::to_string(s.mls_order) : std::string("sph_corrected");
  r["steps"] = s.steps;
  r["dt"] = s.dt;
  r["dt_over_explicit_viscous_limit"] = s.dt / s.dt_explicit;
  r["cfl"] = s.cfl;
  r["time_end"] = s.time_end;
  r["reynolds"] = s.reynolds;
  r["domain_length"] = s.length;
}

void reportBody(YamlNode& r, const RunSummary& s, bool fom) {
  r["energy"]["initial"] = s.ke_initial;
  r["energy"]["final"] = s.ke_final;
  if (s.decaying) r["energy"]["monotone_decay"] = s.ke_monotone;
  r["divergence_after_projection"] = s.divergence;
  YamlNode& tm = r["time"];
  tm["total_s"] = s.total_s;
  tm["step_loop_s"] = s.loop_s;
  phaseTable(tm["phases"], s.phase_names, s.phases);
  for (auto [name, its] : {std::pair<const char*, const IterationCount*>{"helmholtz", &s.helmholtz}, {"poisson", &s.poisson}}) {
    YamlNode& sv = r["solver"][name];
    sv["iterations"]["min"] = its->count ? its->min : 0;
    sv["iterations"]["mean"] = its->mean();
    sv["iterations"]["max"] = its->max;
    sv["preconditioner"] = its == &s.helmholtz ? s.helmholtz_preconditioner : s.poisson_preconditioner;
    sv["preconditioner_setup_s"] = its->setup_s;
    sv["preconditioner_builds"] = its->builds;  // the other solves refreshed it or applied it as it was
    sv["preconditioner_refreshes"] = its->refreshes;
    sv["loss_of_accuracy_accepted"] = its->accepted_loss;  // Belos said unconverged, b - A x met the tolerance
    sv["solve_s"] = its->solve_s;
  }
  r["solver"]["poisson"]["null_space"] = s.poisson_null_space;
  r["memory"]["estimated_peak_bytes_per_rank"] = s.memory_estimate;
  r["memory"]["peak_bytes_max_rank"] = s.memory_peak;
  r["memory"]["baseline_bytes_max_rank"] = s.memory_baseline;
  r["memory"]["bytes_per_particle_marginal"] = s.memory_marginal;
  r["neighbors"]["rebuilds"] = s.rebuilds;
  r["neighbors"]["repartitions"] = s.repartitions;
  if (fom) {
    r["fom"]["particle_steps_per_s"] = s.loop_s > 0 ? static_cast<double>(s.particles) * s.steps / s.loop_s : 0.0;
    r["fom"]["definition"] = "particles x steps / time.step_loop_s";
  }
  BuildInfo::describe(r["build"], s.ranks);
  r["checks"]["healthy"] = s.converged ? "PASSED" : "FAILED";
  r["checks"]["fields_finite"] = s.finite ? "PASSED" : "FAILED";
  r["checks"]["all_steps_run"] = s.complete ? "PASSED" : "FAILED";
}

}  // namespace Isph
