// SPDX-License-Identifier: BSD-3-Clause
// Scenes taylor_green_2d, abc_3d and bench_3d: periodic flows with exact solutions, run with the
// implicit projection solver; every run reports its error against the exact solution and its cost.
#include "FlowRun.hpp"
#include <kernels/WendlandC2.hpp>
#include <kernels/WendlandC4.hpp>
#include <src/AnalyticFlows.hpp>
#include <src/LatticeParticles.hpp>

namespace Isph {

namespace {

using namespace FlowRun;

template <class Flow> Flow makeFlow(const FlowSettings& s);
template <> TaylorGreen makeFlow<TaylorGreen>(const FlowSettings& s) { return {s.amplitude, s.viscosity, s.density, 2.0 * M_PI / s.length}; }
template <> AbcFlow makeFlow<AbcFlow>(const FlowSettings& s) {
  return {s.amplitude, s.amplitude, s.amplitude, s.viscosity, s.density, 2.0 * M_PI / s.length};
}


/// A periodic cube of side domain.length with an exact solution: lattice particles (optionally
/// perturbed), the solution at t = 0 as the initial state, its error at the end.
template <class Flow> class PeriodicCase {
public:
  static constexpr int dim = Flow::dim;
  PeriodicCase(const Flow& flow, const FlowSettings& s, std::string reference)
      : flow_(flow), length_(s.length), resolution_(s.resolution), perturbation_(s.perturbation), viscosity_(s.viscosity), reference_(std::move(reference)) {}

  double length() const { return length_; }
  double spacing() const { return length_ / resolution_; }
  Box<dim> box() const { return Box<dim>::periodicCube(0.0, length_); }
  Particles<dim> particles(MPI_Comm comm) const {
    return makeLatticeParticles<dim>(comm, box(), uniformCounts<dim>(resolution_), perturbation_, 1, InitialLayout::Blocks);
  }
  void initialize(Particles<dim>& P) const {  // the exact solution at t = 0
    const auto x = P.x, u = P.u;
    const auto p = P.p;
    const Flow flow = flow_;
    Kokkos::parallel_for("Isph::Flow::initial", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i) {
      double xi[dim], ue[dim];
      for (int d = 0; d < dim; ++d) xi[d] = x(i, d);
      flow.velocity(xi, 0.0, ue);
      for (int d = 0; d < dim; ++d) u(i, d) = ue[d];
      p(i) = flow.pressure(xi, 0.0);
    });
  }
  void configure(ProjectionSettings&) const {}
  FlowErrors errors(MPI_Comm comm, const Particles<dim>& P, double t) const { return flowErrors(comm, P, flow_, t); }
  double speed() const { return flow_.speed(); }
  double reynolds() const { return flow_.speed() / (viscosity_ * flow_.k); }
  const std::string& reference() const { return reference_; }
  bool decaying() const { return true; }
  double energyScale(double ke_initial) const { return ke_initial; }
  std::string energyScaleName() const { return "its initial value"; }
  void observe(MPI_Comm, const Particles<dim>&, double) {}
  void report(YamlNode&, MPI_Comm, const Particles<dim>&, double) const {}

private:
  Flow flow_;
  double length_;
  int resolution_;
  double perturbation_, viscosity_;
  std::string reference_;
};

class FlowScene : public Scene {
public:
  FlowScene(std::string name, int dim, double viscosity, double time_end, int resolution)
      : name_(std::move(name)), dim_(dim), viscosity_(viscosity), time_end_(time_end), resolution_(resolution) {}
  std::string description() const override {
    if (name_ == "bench_3d")
      return "benchmark: 3D ABC flow sized per rank, warm-up then timed steps, FOM particle-steps/s, VALID or INVALID";
    return dim_ == 2 ? "2D Taylor-Green vortex in the periodic box [0, 2 pi]^2, against its exact solution"
                     : "3D decaying ABC (Beltrami) flow, A = B = C = flow.amplitude, in [0, 2 pi]^3, against its exact solution";
  }
  std::vector<std::string> freeSublists() const override { return {"Belos", "MueLu"}; }
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList p("isph");
    p.set("scene", name_, "scene name");
    commonParameters(p, viscosity_, time_end_, resolution_, "particles per side of the box [0, domain.length]^d");
    p.sublist("domain").set("length", 2.0 * M_PI, "side of the periodic box (length units of the deck); the flow has wavenumber 2 pi / length");
    p.set("perturbation", 0.0, "random perturbation of the initial lattice, in spacings (0 to 0.5)");
    p.sublist("flow").set("amplitude", 1.0, dim_ == 2 ? "velocity amplitude U" : "A = B = C");
    if (name_ == "bench_3d") {
      p.remove("resolution");  // the problem size is benchmark.particles_per_rank
      Teuchos::ParameterList& b = p.sublist("benchmark");
      b.set("particles_per_rank", 30000, "problem size per rank: the global lattice is round(cbrt(ranks x this)) per side");
      b.set("warmup_steps", 3, "untimed steps before the timed ones");
      b.set("timed_steps", 30, "timed steps (official setting)");
      b.set("min_timed_seconds", 60.0, "the timed steps must last at least this long to be VALID (official)");
      b.set("quick", false, "true: quick_timed_steps and quick_min_timed_seconds (a VALID-for-testing run)");
      b.set("quick_timed_steps", 5, "timed steps of the quick setting");
      b.set("quick_min_timed_seconds", 1.0, "minimum timed duration of the quick setting");
      b.set("error_threshold", 1e-2, "relative RMS velocity error against the exact ABC solution must be below this");
      b.set("divergence_threshold", 1e-2, "max |div u| h / |u|max after the projection must be below this");
    }
    return p;
  }
  int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) override {
    FlowSettings s = checkedSettings(deck);
    checkSolverKeys(deck);
    if (s.bench) {  // a fixed problem per rank: the global lattice grows with the rank count
      int ranks = 1;
      MPI_Comm_size(comm, &ranks);
      s.resolution = std::max(16, static_cast<int>(std::lround(std::cbrt(static_cast<double>(s.particles_per_rank) * ranks))));
    }
    const bool c4 = s.kernel == "wendland_c4";
    if (dim_ == 2) {
      PeriodicCase<TaylorGreen> c(makeFlow<TaylorGreen>(s), s, "exact Taylor-Green vortex at the particles' positions (pressure: zero mean)");
      return c4 ? runFlow<PeriodicCase<TaylorGreen>, WendlandC4<2>>(comm, name_, s, deck, options, c)
                : runFlow<PeriodicCase<TaylorGreen>, WendlandC2<2>>(comm, name_, s, deck, options, c);
    }
    PeriodicCase<AbcFlow> c(makeFlow<AbcFlow>(s), s, "exact decaying ABC flow at the particles' positions (pressure: zero mean)");
    return c4 ? runFlow<PeriodicCase<AbcFlow>, WendlandC4<3>>(comm, name_, s, deck, options, c)
              : runFlow<PeriodicCase<AbcFlow>, WendlandC2<3>>(comm, name_, s, deck, options, c);
  }

private:
  std::string name_;
  int dim_;
  double viscosity_, time_end_;
  int resolution_;
};

} // namespace

std::unique_ptr<Scene> makeTaylorGreenScene() { return std::make_unique<FlowScene>("taylor_green_2d", 2, 1.0, 0.5, 64); }
std::unique_ptr<Scene> makeAbcScene() { return std::make_unique<FlowScene>("abc_3d", 3, 0.1, 1.0, 24); }
std::unique_ptr<Scene> makeBenchScene() { return std::make_unique<FlowScene>("bench_3d", 3, 0.1, 1.0, 32); }

} // namespace Isph
