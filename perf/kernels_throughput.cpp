// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): neighbour search and corrected-operator throughput on perturbed
// lattices in a periodic box (also the step's two searches with bench_3d's skin of 1.5
// spacings: the halo's at a rebuild, support + skin, and the pairs within the support among
// those particles, every step, in storage kept between calls), min/median/max over repeats, for every execution space of
// this Kokkos build (thread count from OMP_NUM_THREADS). Prints a table and, with --yaml, YAML.
//   kernels_throughput [--dim 2|3|both] [--sizes N,N,...] [--repeats R] [--tiny] [--yaml]
#include <kernels/CorrectedGradient.hpp>
#include <kernels/CorrectedLaplacian.hpp>
#include <kernels/CorrectionRows.hpp>
#include <kernels/LaplacianCorrection.hpp>
#include <kernels/Lattice.hpp>
#include <kernels/NeighborList.hpp>
#include <kernels/PeriodicImages.hpp>
#include <kernels/Volume.hpp>
#include <kernels/WendlandC2.hpp>
#include "Timing.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace Isph;

namespace {

struct Options {
  std::vector<int> dims{2, 3};
  std::vector<long long> sizes2{10000, 100000, 1000000}, sizes3{10000, 100000, 500000};
  int repeats = 5;
  bool yaml = false;
};

using IsphPerf::Stat;
using IsphPerf::timeIt;

struct Row {
  std::string space;
  int threads, dim;
  long long particles;
  size_t pairs;
  std::string phase;
  Stat t;
};

template <class Space, int Dim> void bench(long long target, int repeats, std::vector<Row>& rows) {
  using Mem = typename Space::memory_space;
  const Space space;
  const int m = std::max(4, static_cast<int>(std::lround(std::pow(static_cast<double>(target), 1.0 / Dim))));
  const auto box = Box<Dim>::periodicCube(0.0, 1.0);
  const auto cells = uniformCounts<Dim>(m);
  const WendlandC2<Dim> w(1.5 / m);
  const auto x = makeLattice(space, box, cells, 0.25, 1);
  const int n = static_cast<int>(x.extent(0));
  WithImages<Dim, Mem> pts;
  NeighborList<Mem> list;
  const Stat search = timeIt(repeats, [&] {
    pts = appendPeriodicImages(space, ConstPointView<Dim, Mem>(x), n, box, w.radius());
    list = buildNeighborList(space, ConstPointView<Dim, Mem>(pts.x), n, n + pts.numImages(), w.radius());
  });
  // the step's path: a halo out to the support plus a skin of 1.5 spacings (bench_3d's), whose
  // ghosts a rebuild marks; then, every step, the pairs within the support among those points
  WithImages<Dim, Mem> skin_pts = appendPeriodicImages(space, ConstPointView<Dim, Mem>(x), n, box, w.radius() + 1.5 / m);
  const int n_skin = n + skin_pts.numImages();
  {
    NeighborSearch<Dim, Mem> store;
    findNeighbors(space, ConstPointView<Dim, Mem>(skin_pts.x), n, n_skin, w.radius(), store);  // storage settles
  }
  CellList<Dim, Mem> mark_cells;
  Kokkos::View<int*, Mem> used("Isph::Bench::used", skin_pts.numImages() + 1);
  const Stat halo_mark =
      timeIt(repeats, [&] { markNeighbors(space, ConstPointView<Dim, Mem>(skin_pts.x), n, n_skin, w.radius() + 1.5 / m, mark_cells, used); });
  NeighborSearch<Dim, Mem> store;
  const Stat step_search = timeIt(repeats, [&] { findNeighbors(space, ConstPointView<Dim, Mem>(skin_pts.x), n, n_skin, w.radius(), store); });
  skin_pts = {};
  store = {};
  mark_cells = {};
  const int total = n + pts.numImages();
  Neighborhood<Dim, Mem> nb(pts.x, list);
  ScalarView<Mem> V("Isph::Bench::V", total), f("Isph::Bench::f", total), lap("Isph::Bench::lap", n), coeff("Isph::Bench::a", list.numPairs());
  TensorView<Dim, Mem> G("Isph::Bench::G", n), L("Isph::Bench::L", n);
  PointView<Dim, Mem> grad("Isph::Bench::grad", n);
  const auto px = pts.x;
  Kokkos::parallel_for(
      "Isph::Bench::field", Kokkos::RangePolicy<Space>(space, 0, total),
      KOKKOS_LAMBDA(int i) { f(i) = Kokkos::Experimental::sin(6.28 * px(i, 0)) * Kokkos::Experimental::cos(6.28 * px(i, 1)); });
  const Stat correction = timeIt(repeats, [&] {
    computeVolumes(space, nb, w, V);
    copyToImages(space, pts.source, n, V);
    computeCorrections(space, nb, w, ConstScalarView<Mem>(V), G, L);  // G and L in one pass, pair by pair
  });
  PointView<Dim, Mem> B("Isph::Bench::B", n);
  const Stat correction_rows = timeIt(repeats, [&] {  // the step's path: G, L, B and the Laplacian rows from one row buffer
    computeCorrectionsAndRows(space, nb, w, ConstScalarView<Mem>(V), G, L, B, coeff);
  });
  const Stat gradient =
      timeIt(repeats, [&] { correctedGradient(space, nb, w, ConstScalarView<Mem>(V), ConstTensorView<Dim, Mem>(G), ConstScalarView<Mem>(f), grad); });
  const Stat laplacian = timeIt(repeats, [&] {
    correctedLaplacian(space, nb, w, ConstScalarView<Mem>(V), ConstTensorView<Dim, Mem>(G), ConstTensorView<Dim, Mem>(L), ConstScalarView<Mem>(f), lap);
  });
  const Stat rows_fill =
      timeIt(repeats, [&] { laplacianCoefficients(space, nb, w, ConstScalarView<Mem>(V), ConstTensorView<Dim, Mem>(G), ConstTensorView<Dim, Mem>(L), coeff); });
  const int threads = Space().concurrency();
  const std::string name = Space::name();
  for (auto& [phase, t] : std::vector<std::pair<std::string, Stat>>{{"neighbor_search", search},
                                                                    {"halo_mark", halo_mark},
                                                                    {"step_search", step_search},
                                                                    {"correction_tensors", correction},
                                                                    {"correction_rows", correction_rows},
                                                                    {"gradient", gradient},
                                                                    {"laplacian", laplacian},
                                                                    {"laplacian_rows", rows_fill}})
    rows.push_back({name, threads, Dim, n, list.numPairs(), phase, t});
}

template <class Space> void benchSpace(const Options& o, std::vector<Row>& rows) {
  for (int dim : o.dims)
    for (long long size : dim == 2 ? o.sizes2 : o.sizes3) {
      if (dim == 2)
        bench<Space, 2>(size, o.repeats, rows);
      else
        bench<Space, 3>(size, o.repeats, rows);
    }
}

std::vector<long long> parseSizes(const char* s) {
  std::vector<long long> v;
  for (const char* p = s; *p;) {
    char* end = nullptr;
    v.push_back(std::strtoll(p, &end, 10));
    if (end == p || v.back() <= 0) {
      std::fprintf(stderr, "kernels_throughput: --sizes expects positive integers separated by commas, got '%s'\n", s);
      std::exit(2);
    }
    p = *end == ',' ? end + 1 : end;
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto next = [&]() -> const char* {
      if (a + 1 >= argc) {
        std::fprintf(stderr, "kernels_throughput: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--tiny") {
      o.sizes2 = {2000};
      o.sizes3 = {1000};
      o.repeats = 2;
    } else if (arg == "--dim") {
      const std::string d = next();
      o.dims = d == "2" ? std::vector<int>{2} : d == "3" ? std::vector<int>{3} : std::vector<int>{2, 3};
    } else if (arg == "--sizes") {
      o.sizes2 = o.sizes3 = parseSizes(next());
    } else if (arg == "--repeats") {
      o.repeats = std::max(1, std::atoi(next()));
    } else if (arg == "--yaml") {
      o.yaml = true;
    } else {
      std::fprintf(stderr, "kernels_throughput: unknown option %s\n", arg.c_str());
      return 2;
    }
  }
  std::vector<Row> rows;
  benchSpace<Kokkos::Serial>(o, rows);
#ifdef KOKKOS_ENABLE_OPENMP
  benchSpace<Kokkos::OpenMP>(o, rows);
#endif
  std::printf("%-8s %3s %3s %9s %11s %-19s %10s %10s %10s %12s %12s\n", "space", "thr", "dim", "particles", "pairs", "phase", "min_s", "median_s", "max_s",
              "particles/s", "pairs/s");
  for (const auto& r : rows)
    std::printf("%-8s %3d %3d %9lld %11zu %-19s %10.4g %10.4g %10.4g %12.4g %12.4g\n", r.space.c_str(), r.threads, r.dim, r.particles, r.pairs, r.phase.c_str(),
                r.t.min, r.t.median, r.t.max, r.particles / r.t.median, r.pairs / r.t.median);
  if (o.yaml) {
    std::printf("benchmark: kernels_throughput\nrepeats: %d\nresults:\n", o.repeats);
    for (const auto& r : rows)
      std::printf("  - {space: %s, threads: %d, dim: %d, particles: %lld, pairs: %zu, phase: %s, min_s: %.6g, median_s: %.6g, max_s: %.6g, "
                  "particles_per_s: %.6g, pairs_per_s: %.6g}\n",
                  r.space.c_str(), r.threads, r.dim, r.particles, r.pairs, r.phase.c_str(), r.t.min, r.t.median, r.t.max, r.particles / r.t.median,
                  r.pairs / r.t.median);
  }
  return 0;
}
