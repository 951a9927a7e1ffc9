// SPDX-License-Identifier: BSD-3-Clause
// Scene pb_wall_1d: the electric double layer of one charged plane wall, the Poisson-Boltzmann
// equation solved by Newton's method (src/PoissonBoltzmann.hpp) on a 2D strip periodic along
// the wall, against Gouy-Chapman (references/DoubleLayers.hpp). The strip's far side is a wall
// at psi = 0, many Debye lengths away (default kappa H = 20: the exact layer's potential there
// is 4 tanh(zeta/4) e^{-20}, below 1e-8). No flow: only the geometry, the potential and its report.
#include "../FlowReport.hpp"
#include "../ReportFiles.hpp"
#include "../Scene.hpp"
#include "../pieces/WalledBox.hpp"
#include "ElectrokineticDeck.hpp"
#include <kernels/ScalarError.hpp>
#include <kernels/ScalarTransport.hpp>
#include <references/DoubleLayers.hpp>
#include <src/BuildInfo.hpp>
#include <src/Migration.hpp>
#include <src/Partitioner.hpp>
#include <src/PhaseTimer.hpp>
#include <src/PoissonBoltzmann.hpp>
#include <cstdio>

namespace Isph {

namespace {

struct StripSettings {
  FlowSettings flow;  ///< resolution, kernel, skin and walls (the WalledBox's and the mirror's keys)
  double height = 1.0, length = 0.25;
  ElectrokineticSettings ek;
};

StripSettings readStrip(const Teuchos::ParameterList& d) {
  StripSettings s;
  s.flow.resolution = d.get<int>("resolution");
  const KernelSettings k = readKernelKeys(d);
  s.flow.kernel = k.kernel;
  s.flow.h_over_dx = k.h_over_dx;
  s.flow.skin = k.skin;
  readWallSettings(d.sublist("walls"), s.flow);
  s.height = d.sublist("strip").get<double>("height");
  s.length = d.sublist("strip").get<double>("length");
  require(s.flow.resolution >= 8, "resolution must be at least 8 particles across the strip, got " + std::to_string(s.flow.resolution));
  require(s.height > 0.0 && std::isfinite(s.height), "strip.height must be > 0");
  require(s.length > 0.0 && std::isfinite(s.length), "strip.length must be > 0 (in heights)");
  s.ek = readElectrokinetics(d);
  requirePatternFits(d, s.ek, std::round(s.length * s.flow.resolution) * s.height / s.flow.resolution);
  return s;
}

template <class Kernel> int runStrip(MPI_Comm comm, const StripSettings& s, const Teuchos::ParameterList& deck, const RunOptions& options) {
  constexpr int Dim = 2;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const double t0 = MPI_Wtime();
  PhaseTimer timer({"setup", "partition", "neighbors", "correction", "potential"});
  const double H = s.height, dx = H / s.flow.resolution;
  const double L = std::round(s.length * s.flow.resolution) * dx;
  const double extent[2] = {L, H};
  const bool walled[2] = {false, true};
  WalledBox<Dim> geometry(s.flow, dx, extent, walled, H);
  geometry.add(plane(Dim, 1, 0.0, 1));
  geometry.add(plane(Dim, 1, H, -1));
  Particles<Dim> P;
  {
    auto t = timer.time("setup");
    P = geometry.particles(comm);
  }
  if (ranks > 1) {
    auto t = timer.time("partition");
    migrate(comm, P, Kokkos::View<const int*, MemSpace>(partition(comm, P)));
  }
  const Kernel w(s.flow.h_over_dx * dx);
  Discretization<Dim, Kernel> disc(comm, geometry.box(), w, s.flow.skin * dx);
  disc.setWalls(s.flow.wall_distance, s.flow.wall_min_distance * dx, false);
  MatrixPattern pattern;
  {
    auto t = timer.time("neighbors");
    disc.rebuild(P);
    fillMatrixPattern(disc.columns(), disc.neighbors(), pattern, true);
  }
  {
    auto t = timer.time("correction");
    const std::string why = disc.refresh(P);
    require(why.empty(), why);
    disc.wallDistances(P);
  }
  PoissonBoltzmann<Dim, Kernel> pb(comm, s.ek.pb, s.ek.solver);
  ScalarView<MemSpace> psi("Isph::DoubleLayer::psi", P.size()), wall("Isph::DoubleLayer::wall", P.size());
  NewtonStats st;
  {
    auto t = timer.time("potential");
    pb.setColumns(disc.columns(), P);
    pb.setPattern(pattern);
    wallPotential(ExecSpace(), P.size(), s.ek.wall, Kokkos::View<const int*, MemSpace>(P.kind), ConstPointView<Dim, MemSpace>(P.x),
                  ConstPointView<Dim, MemSpace>(P.normal), wall);
    st = pb.solve(disc, P, wall, psi);
  }
  const GouyChapman exact{s.ek.zeta[0], 1.0 / s.ek.pb.debye_length, s.ek.pb.linear};
  double largest = 0.0;
  const auto sums = scalarErrorSums(ExecSpace(), disc.numFluid(), exact, ConstPointView<Dim, MemSpace>(P.x), ConstScalarView<MemSpace>(psi),
                                    ConstScalarView<MemSpace>(P.volume), largest);
  ScalarErrorSums all;
  MPI_Allreduce(&sums, &all, ScalarErrorSums::n, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, comm);
  const bool uniform = s.ek.wall.patches == 0 && s.ek.wavelength == 0.0;  // else no exact layer: the error is not reported
  const double l2 = !uniform ? std::nan("") : all.e2 > 0.0 ? std::sqrt(all.de2 / all.e2) : std::sqrt(all.de2);
  if (!uniform) largest = std::nan("");
  MixingSums mean = mixingSums(ExecSpace(), disc.numFluid(), ConstScalarView<MemSpace>(P.volume), ConstScalarView<MemSpace>(psi));
  MPI_Allreduce(MPI_IN_PLACE, &mean.volume, MixingSums::n, MPI_DOUBLE, MPI_SUM, comm);
  long long counts[2] = {P.n_owned, disc.numFluid()};
  MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_LONG_LONG, MPI_SUM, comm);
  const auto phases = timer.reduce(comm);
  const bool valid = st.converged && std::isfinite(mean.vc);

  YamlNode report;
  YamlNode& r = report["isph"];
  r["scene"] = "pb_wall_1d";
  r["dimension"] = Dim;
  r["particles"] = counts[0];
  r["fluid_particles"] = counts[1];
  r["ranks"] = ranks;
  r["resolution"] = s.flow.resolution;
  r["units"] = s.ek.si ? "si" : "thermal";
  r["debye_length"] = s.ek.pb.debye_length;
  r["thermal_voltage"] = s.ek.thermal_voltage;
  r["debye_length_over_dx"] = s.ek.pb.debye_length / dx;
  r["kappa_height"] = H / s.ek.pb.debye_length;
  r["model"] = s.ek.pb.linear ? "debye_huckel" : "nonlinear";
  r["walls"] = s.ek.pb.walls == ScalarWall::Dirichlet ? "zeta" : "charge";
  r["zeta"] = s.ek.zeta[0];
  r["charge"] = s.ek.charge[0];
  YamlNode& e = r["error"];
  e["reference"] = std::string(s.ek.pb.linear ? "Debye-Hueckel layer psi = zeta exp(-kappa y)" : "Gouy-Chapman psi = 4 artanh(tanh(zeta/4) exp(-kappa y))") +
                   (s.ek.pb.walls == ScalarWall::Neumann ? ", zeta from the charge (Grahame: sigma = 2 sinh(zeta/2))" : "");
  if (!uniform) e["reference"] = "none: the wall has patches or a pattern (no exact layer)";
  e["potential_l2_relative"] = l2;
  e["potential_mean"] = mean.vc / mean.volume;  // volume-weighted over the fluid
  e["potential_max"] = largest;
  YamlNode& n = r["newton"];
  n["converged"] = st.converged;
  n["iterations"] = st.iterations;
  n["linear_iterations"] = st.linear_iterations;
  n["residual_history"] = st.residuals;
  n["update_history"] = st.updates;
  if (!st.failure.empty()) n["failure"] = st.failure;
  r["time"]["total_s"] = MPI_Wtime() - t0;
  phaseTable(r["time"]["phases"], timer.names(), phases);
  BuildInfo::describe(r["build"], ranks);
  r["valid"] = valid;
  if (rank == 0) {
    std::fprintf(stderr,
                 "isph pb_wall_1d: %lld particles on %d rank(s), kappa dx = %.3g; Newton %d iterations (%s); potential error %.3e (L2 relative), %.3e (max)\n",
                 counts[0], ranks, dx / s.ek.pb.debye_length, st.iterations, st.converged ? "converged" : st.failure.c_str(), l2, largest);
    publishReport(options, report, deck);
  }
  return valid ? 0 : 1;
}

class DoubleLayerScene : public Scene {
public:
  std::string description() const override {
    return "2D electric double layer of a charged wall: nonlinear Poisson-Boltzmann by Newton's method against Gouy-Chapman";
  }
  std::vector<std::string> freeSublists() const override { return {"Belos", "MueLu", "patches"}; }
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList p("isph");
    p.set("scene", std::string("pb_wall_1d"), "scene name");
    p.set("resolution", 80, "particles across the strip's height");
    p.sublist("strip").set("height", 1.0, "distance H from the charged wall (y = 0) to the far side (psi = 0 there)");
    p.sublist("strip").set("length", 0.25, "periodic length along the wall, in heights (at least two kernel supports plus skin)");
    p.sublist("kernel").set("name", std::string("wendland_c2"), describeChoices(kernelTypes()));
    p.sublist("kernel").set("h_over_dx", 1.5, "smoothing length h in spacings (support 2h)");
    p.sublist("neighbors").set("skin", 0.5, "extra halo radius, in spacings");
    wallParameters(p);
    p.remove("solids");
    electrokineticParameters(p, 0.05, 1.0, false);
    return p;
  }
  int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) override {
    const StripSettings s = readStrip(deck);
    return withKernel<2>(s.flow.kernel, [&](auto kernel) { return runStrip<typename decltype(kernel)::type>(comm, s, deck, options); });
  }
};

}  // namespace

std::unique_ptr<Scene> makeDoubleLayerScene() {
  return std::make_unique<DoubleLayerScene>();
}

}  // namespace Isph
