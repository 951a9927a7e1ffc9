// SPDX-License-Identifier: BSD-3-Clause
// Scene `operators`: a perturbed lattice in the unit periodic box, distributed over the ranks,
// with its halo, neighbour lists, correction tensors and operators; reports the operators'
// errors on a manufactured field against their cost.
#include "FlowDeck.hpp"
#include "FlowReport.hpp"
#include "ReportFiles.hpp"
#include "Scene.hpp"
#include <kernels/ManufacturedField.hpp>
#include <kernels/StandardLaplacian.hpp>
#include <src/BuildInfo.hpp>
#include <src/Deck.hpp>
#include <src/Discretization.hpp>
#include <src/LatticeParticles.hpp>
#include <src/Migration.hpp>
#include <src/Partitioner.hpp>
#include <src/PhaseTimer.hpp>
#include <src/Yaml.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sys/stat.h>

namespace Isph {

namespace {

struct Settings {
  int dimension, resolution, repeats;
  double perturbation, h_over_dx, skin;
  KernelType kernel;
};

Settings checkedSettings(const Teuchos::ParameterList& deck) {
  Settings s;
  s.dimension = deck.get<int>("dimension");
  s.resolution = deck.get<int>("resolution");
  s.repeats = deck.get<int>("repeats");
  s.perturbation = readPerturbation(deck);
  const KernelSettings k = readKernelKeys(deck);
  s.kernel = k.kernel;
  s.h_over_dx = k.h_over_dx;
  s.skin = k.skin;
  require(s.dimension == 2 || s.dimension == 3, "dimension must be 2 or 3, got " + std::to_string(s.dimension));
  require(s.resolution >= 4, "resolution must be at least 4 particles per side, got " + std::to_string(s.resolution));
  require(s.repeats >= 1, "repeats must be at least 1, got " + std::to_string(s.repeats));
  requirePeriodicRoom(s.h_over_dx, s.skin, 0, s.resolution);  // a cube: every direction alike
  return s;
}

template <int Dim, class Kernel> int runScene(MPI_Comm comm, const Settings& s, const Teuchos::ParameterList& deck, const RunOptions& options) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const double t0 = MPI_Wtime();
  PhaseTimer timer({"setup", "partition", "neighbors", "correction", "operators"});
  const auto box = Box<Dim>::periodicCube(0.0, 1.0);
  const auto cells = uniformCounts<Dim>(s.resolution);
  const double dx = 1.0 / s.resolution;
  const Kernel w(s.h_over_dx * dx);
  Particles<Dim> P;
  {
    auto t = timer.time("setup");
    P = makeLatticeParticles<Dim>(comm, box, cells, s.perturbation, 1, InitialLayout::Blocks);
  }
  if (ranks > 1) {  // one rank has nothing to balance
    auto t = timer.time("partition");
    migrate(comm, P, Kokkos::View<const int*, MemSpace>(partition(comm, P)));
  }
  Discretization<Dim, Kernel> disc(comm, box, w, s.skin * dx);
  ScalarView<MemSpace> f, lap, lap_std, div;
  PointView<Dim, MemSpace> grad, gf;
  for (int r = 0; r < s.repeats; ++r) {
    {
      auto t = timer.time("neighbors");
      disc.rebuild(P);
    }
    {
      auto t = timer.time("correction");
      disc.refresh(P);
    }
    if (r == 0) {  // manufactured field f = prod sin(2 pi x_d), and its exact gradient for the divergence
      f = ScalarView<MemSpace>("Isph::Operators::f", P.size());
      gf = PointView<Dim, MemSpace>("Isph::Operators::gradf", P.size());
      manufacturedField(ExecSpace(), P.n_owned, 2.0 * M_PI, ConstPointView<Dim, MemSpace>(P.x), f, gf);
      disc.halo().update(f);
      disc.halo().update(gf);
      grad = PointView<Dim, MemSpace>("Isph::Operators::grad", P.n_owned);
      lap = ScalarView<MemSpace>("Isph::Operators::lap", P.n_owned);
      lap_std = ScalarView<MemSpace>("Isph::Operators::lapStd", P.n_owned);
      div = ScalarView<MemSpace>("Isph::Operators::div", P.n_owned);
    }
    auto t = timer.time("operators");
    disc.gradient(P, f, grad);
    disc.laplacian(P, f, lap);
    disc.divergence(P, gf, div);
    standardLaplacian(ExecSpace(), disc.neighborhood(), w, ConstScalarView<MemSpace>(P.volume), ConstScalarView<MemSpace>(f), lap_std);
  }
  // errors against the exact gradient and Laplacian -D (2 pi)^2 f
  const OperatorErrorSums local = manufacturedErrors(ExecSpace(), P.n_owned, Dim * 4.0 * M_PI * M_PI, ConstScalarView<MemSpace>(f),
                                                     ConstPointView<Dim, MemSpace>(gf), ConstPointView<Dim, MemSpace>(grad), ConstScalarView<MemSpace>(lap),
                                                     ConstScalarView<MemSpace>(div), ConstScalarView<MemSpace>(lap_std));
  OperatorErrorSums all{};
  MPI_Allreduce(&local, &all, OperatorErrorSums::n, MPI_DOUBLE, MPI_SUM, comm);
  long long counts[3] = {P.n_owned, P.n_ghost, static_cast<long long>(disc.neighbors().numPairs())}, totals[3];
  MPI_Allreduce(counts, totals, 3, MPI_LONG_LONG, MPI_SUM, comm);
  const auto phases = timer.reduce(comm);
  const double total = MPI_Wtime() - t0;

  YamlNode report;
  YamlNode& r = report["isph"];
  r["scene"] = "operators";
  r["dimension"] = Dim;
  r["particles"] = totals[0];
  r["ranks"] = ranks;
  r["threads"] = Kokkos::DefaultExecutionSpace().concurrency();
  r["resolution"] = s.resolution;
  r["perturbation"] = s.perturbation;
  r["kernel"] = choiceName(s.kernel, kernelTypes());
  r["h_over_dx"] = s.h_over_dx;
  r["neighbors"]["pairs"] = totals[2];
  r["neighbors"]["per_particle"] = static_cast<double>(totals[2]) / totals[0];
  r["neighbors"]["ghosts"] = totals[1];
  YamlNode& e = r["error"];
  e["reference"] = "f = prod_d sin(2 pi x_d); relative RMS over particles";
  e["gradient"] = std::sqrt(all.grad_e / all.grad_n);
  e["laplacian"] = std::sqrt(all.lap_e / all.lap_n);
  e["divergence"] = std::sqrt(all.div_e / all.lap_n);
  e["uncorrected_laplacian"] = std::sqrt(all.std_e / all.lap_n);
  r["time"]["total_s"] = total;
  r["time"]["repeats"] = s.repeats;
  phaseTable(r["time"]["phases"], timer.names(), phases);
  const double op = phases[4].max / s.repeats;
  r["throughput"]["operators_particles_per_s"] = op > 0 ? totals[0] / op : 0.0;
  r["throughput"]["operators_pairs_per_s"] = op > 0 ? totals[2] / op : 0.0;
  BuildInfo::describe(r["build"], ranks);
  if (rank == 0) {
    std::fprintf(stderr, "isph operators: %dD, %lld particles on %d rank(s), %lld pairs; errors: gradient %.3e, laplacian %.3e (uncorrected %.3e)\n", Dim,
                 totals[0], ranks, totals[2], std::sqrt(all.grad_e / all.grad_n), std::sqrt(all.lap_e / all.lap_n), std::sqrt(all.std_e / all.lap_n));
    publishReport(options, report, deck);
  }
  return 0;
}

class OperatorsScene : public Scene {
public:
  std::string description() const override { return "corrected SPH operators on a perturbed lattice in the unit periodic box: errors and cost"; }
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList p("isph");
    p.set("scene", std::string("operators"), "scene name");
    p.set("dimension", 2, "2 or 3");
    p.set("resolution", 128, "particles per side of the unit box");
    p.set("perturbation", 0.25, "random lattice perturbation, in spacings, 0 to 0.5");
    p.set("repeats", 3, "times the neighbour search, correction and operators are run (for timing)");
    p.sublist("kernel").set("name", std::string("wendland_c2"), describeChoices(kernelTypes()));
    p.sublist("kernel").set("h_over_dx", 1.5, "smoothing length h in spacings (support 2h)");
    p.sublist("neighbors").set("skin", 0.0, "extra neighbour-search radius, in spacings");
    return p;
  }
  int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) override {
    const Settings s = checkedSettings(deck);
    if (s.dimension == 2) return withKernel<2>(s.kernel, [&](auto kernel) { return runScene<2, typename decltype(kernel)::type>(comm, s, deck, options); });
    return withKernel<3>(s.kernel, [&](auto kernel) { return runScene<3, typename decltype(kernel)::type>(comm, s, deck, options); });
  }
};

}  // namespace

std::unique_ptr<Scene> makeOperatorsScene() {
  return std::make_unique<OperatorsScene>();
}

}  // namespace Isph
