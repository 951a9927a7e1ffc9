// SPDX-License-Identifier: BSD-3-Clause
// Scene `operators`: a perturbed lattice in the unit periodic box, distributed over the ranks,
// with its halo, neighbour lists, correction tensors and operators; reports the operators'
// errors on a manufactured field against their cost.
#include "ReportFiles.hpp"
#include "Scene.hpp"
#include <kernels/FieldSums.hpp>
#include <kernels/StandardLaplacian.hpp>
#include <kernels/WendlandC2.hpp>
#include <kernels/WendlandC4.hpp>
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

namespace Isph::Detail {
struct ErrorFields {  // squared errors and norms, summed over particles and ranks
  double grad_e = 0, grad_n = 0, lap_e = 0, lap_n = 0, std_e = 0, div_e = 0;
};
using Sums = FieldSums<ErrorFields>;
} // namespace Isph::Detail

namespace Isph {

namespace {
using Detail::Sums;

struct Settings {
  int dimension, resolution, repeats;
  double perturbation, h_over_dx, skin;
  std::string kernel;
};

Settings checkedSettings(const Teuchos::ParameterList& deck) {
  Settings s;
  s.dimension = deck.get<int>("dimension");
  s.resolution = deck.get<int>("resolution");
  s.repeats = deck.get<int>("repeats");
  s.perturbation = deck.get<double>("perturbation");
  s.kernel = deck.sublist("kernel").get<std::string>("name");
  s.h_over_dx = deck.sublist("kernel").get<double>("h_over_dx");
  s.skin = deck.sublist("neighbors").get<double>("skin");
  auto need = [](bool ok, const std::string& msg) {
    if (!ok) throw DeckError(msg);
  };
  need(s.dimension == 2 || s.dimension == 3, "dimension must be 2 or 3, got " + std::to_string(s.dimension));
  need(s.resolution >= 4, "resolution must be at least 4 particles per side, got " + std::to_string(s.resolution));
  need(s.repeats >= 1, "repeats must be at least 1, got " + std::to_string(s.repeats));
  need(s.perturbation >= 0.0 && s.perturbation <= 0.5, "perturbation must be in [0, 0.5] spacings");
  need(s.kernel == "wendland_c2" || s.kernel == "wendland_c4", "kernel.name must be wendland_c2 or wendland_c4, got '" + s.kernel + "'");
  need(s.h_over_dx >= 1.0 && s.h_over_dx <= 4.0, "kernel.h_over_dx must be in [1, 4]");
  need(s.skin >= 0.0, "neighbors.skin must be >= 0 spacings");
  const double cutoff = (2.0 * s.h_over_dx + s.skin) / s.resolution;
  need(2.0 * cutoff <= 1.0, "the kernel support plus skin (" + std::to_string(cutoff) +
                                ") must not exceed half the periodic box (0.5): raise resolution or lower kernel.h_over_dx");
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
      const auto x = P.x;
      Kokkos::parallel_for("Isph::Operators::field", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i) {
        const double k = 2.0 * M_PI;
        double v = 1.0;
        for (int d = 0; d < Dim; ++d) v *= Kokkos::Experimental::sin(k * x(i, d));
        f(i) = v;
        for (int d = 0; d < Dim; ++d) {
          double g = k * Kokkos::Experimental::cos(k * x(i, d));
          for (int e = 0; e < Dim; ++e)
            if (e != d) g *= Kokkos::Experimental::sin(k * x(i, e));
          gf(i, d) = g;
        }
      });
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
  Sums local{};
  {
    const double k2 = Dim * 4.0 * M_PI * M_PI;
    Kokkos::parallel_reduce("Isph::Operators::errors", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, Sums& a) {
      for (int d = 0; d < Dim; ++d) {
        a.grad_e += (grad(i, d) - gf(i, d)) * (grad(i, d) - gf(i, d));
        a.grad_n += gf(i, d) * gf(i, d);
      }
      const double l = -k2 * f(i);
      a.lap_e += (lap(i) - l) * (lap(i) - l);
      a.lap_n += l * l;
      a.std_e += (lap_std(i) - l) * (lap_std(i) - l);
      a.div_e += (div(i) - l) * (div(i) - l);
    }, Kokkos::Sum<Sums>(local));
  }
  Sums all{};
  MPI_Allreduce(&local, &all, Sums::n, MPI_DOUBLE, MPI_SUM, comm);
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
  r["kernel"] = s.kernel;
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
  for (std::size_t k = 0; k < phases.size(); ++k) {
    YamlNode& ph = r["time"]["phases"][timer.names()[k]];
    ph["min"] = phases[k].min;
    ph["mean"] = phases[k].mean;
    ph["max"] = phases[k].max;
  }
  const double op = phases[4].max / s.repeats;
  r["throughput"]["operators_particles_per_s"] = op > 0 ? totals[0] / op : 0.0;
  r["throughput"]["operators_pairs_per_s"] = op > 0 ? totals[2] / op : 0.0;
  BuildInfo::describe(r["build"], ranks);
  if (rank == 0) {
    std::fprintf(stderr, "isph operators: %dD, %lld particles on %d rank(s), %lld pairs; errors: gradient %.3e, laplacian %.3e (uncorrected %.3e)\n",
                 Dim, totals[0], ranks, totals[2], std::sqrt(all.grad_e / all.grad_n), std::sqrt(all.lap_e / all.lap_n),
                 std::sqrt(all.std_e / all.lap_n));
    publishReport(options, report, deck);
  }
  return 0;
}

class OperatorsScene : public Scene {
public:
  std::string description() const override {
    return "corrected SPH operators on a perturbed lattice in the unit periodic box: errors and cost";
  }
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList p("isph");
    p.set("scene", std::string("operators"), "scene name");
    p.set("dimension", 2, "2 or 3");
    p.set("resolution", 128, "particles per side of the unit box");
    p.set("perturbation", 0.25, "random lattice perturbation, in spacings, 0 to 0.5");
    p.set("repeats", 3, "times the neighbour search, correction and operators are run (for timing)");
    p.sublist("kernel").set("name", std::string("wendland_c2"), "wendland_c2 or wendland_c4");
    p.sublist("kernel").set("h_over_dx", 1.5, "smoothing length h in spacings (support 2h)");
    p.sublist("neighbors").set("skin", 0.0, "extra neighbour-search radius, in spacings");
    return p;
  }
  int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) override {
    const Settings s = checkedSettings(deck);
    const bool c4 = s.kernel == "wendland_c4";
    if (s.dimension == 2) return c4 ? runScene<2, WendlandC4<2>>(comm, s, deck, options) : runScene<2, WendlandC2<2>>(comm, s, deck, options);
    return c4 ? runScene<3, WendlandC4<3>>(comm, s, deck, options) : runScene<3, WendlandC2<3>>(comm, s, deck, options);
  }
};

} // namespace

std::unique_ptr<Scene> makeOperatorsScene() { return std::make_unique<OperatorsScene>(); }

} // namespace Isph
