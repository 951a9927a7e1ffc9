// SPDX-License-Identifier: BSD-3-Clause
// Distributed particles under mpirun -np 1, 2, 4: Zoltan2 partition and migration conserve the
// particles and their fields; the halo holds every ghost that is needed and nothing more; the
// corrected operators on the distributed set equal the one-rank result.
#include "DistributedLattice.hpp"
#include <gtest/gtest.h>
#include <kernels/WendlandC2.hpp>
#include <src/Discretization.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

using namespace Isph;

namespace {

MPI_Comm world() {
  return MPI_COMM_WORLD;
}
int myRank() {
  int r = 0;
  MPI_Comm_rank(world(), &r);
  return r;
}

template <class V> auto host(const V& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

/// Every rank's owned (gid, position, rank), on every rank.
template <int Dim> struct Everyone {
  std::vector<GO> gid;
  std::vector<double> x;  // Dim per particle
  std::vector<int> rank;
};
template <int Dim> Everyone<Dim> gatherOwned(const Particles<Dim>& P) {
  int size = 1;
  MPI_Comm_size(world(), &size);
  const int n = P.n_owned;
  std::vector<int> counts(size), displs(size + 1, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world());
  for (int q = 0; q < size; ++q) displs[q + 1] = displs[q] + counts[q];
  auto hx = host(P.x);
  auto hg = host(P.gid);
  std::vector<GO> g(hg.data(), hg.data() + n);
  std::vector<double> x(static_cast<std::size_t>(n) * Dim);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) x[Dim * i + d] = hx(i, d);
  Everyone<Dim> all;
  all.gid.resize(displs[size]);
  all.x.resize(static_cast<std::size_t>(displs[size]) * Dim);
  all.rank.resize(displs[size]);
  MPI_Allgatherv(g.data(), n, MPI_LONG_LONG, all.gid.data(), counts.data(), displs.data(), MPI_LONG_LONG, world());
  std::vector<int> cd(size), dd(size);
  for (int q = 0; q < size; ++q) {
    cd[q] = counts[q] * Dim;
    dd[q] = displs[q] * Dim;
    for (int k = displs[q]; k < displs[q + 1]; ++k) all.rank[k] = q;
  }
  MPI_Allgatherv(x.data(), n * Dim, MPI_DOUBLE, all.x.data(), cd.data(), dd.data(), MPI_DOUBLE, world());
  return all;
}

template <int Dim> void checkMigration(const Box<Dim>& box, const Kokkos::Array<int, Dim>& m) {
  const auto P = IsphTest::partitionedLattice<Dim>(world(), box, m, 0.3);
  long long total = 1;
  for (int d = 0; d < Dim; ++d) total *= m[d];
  const auto all = gatherOwned(P);
  ASSERT_EQ(static_cast<long long>(all.gid.size()), total);
  std::vector<GO> sorted = all.gid;
  std::sort(sorted.begin(), sorted.end());
  for (long long g = 0; g < total; ++g) ASSERT_EQ(sorted[g], g) << "global ids lost or duplicated";
  EXPECT_EQ(P.n_ghost, 0);
  EXPECT_LT(loadImbalance(world(), P.n_owned), 1.1);
  auto x = host(P.x);
  auto u = host(P.u);
  auto p = host(P.p);
  auto V = host(P.volume);
  auto gid = host(P.gid);
  auto kind = host(P.kind);
  auto owner = host(P.owner);
  for (int i = 0; i < P.n_owned; ++i) {
    const GO g = gid(i);
    if (i > 0) {
      ASSERT_LT(gid(i - 1), g) << "owned particles sorted by global id";
    }
    for (int d = 0; d < Dim; ++d) {
      ASSERT_EQ(x(i, d), latticeCoordinate<Dim>(box, m, 0.3, 3, g, d));
      ASSERT_EQ(u(i, d), IsphTest::tagU(g, d));
    }
    ASSERT_EQ(p(i), IsphTest::tagP(g));
    ASSERT_EQ(V(i), 0.5 * static_cast<double>(g));
    ASSERT_EQ(kind(i), static_cast<int>(g % 2));
    ASSERT_EQ(owner(i), myRank());
  }
}

/// Brute force: (gid, shift) of every particle image within the cutoff of an owned particle.
template <int Dim> std::set<std::pair<GO, int>> requiredGhosts(const Box<Dim>& box, const Everyone<Dim>& all, const Particles<Dim>& P, double cutoff) {
  auto x = host(P.x);
  std::set<std::pair<GO, int>> need;
  for (std::size_t k = 0; k < all.gid.size(); ++k)
    for (int s = 0; s < Box<Dim>::numShifts(); ++s) {
      if (!box.shiftAllowed(s) || (all.rank[k] == myRank() && s == Box<Dim>::zeroShift())) continue;
      double y[Dim];
      for (int d = 0; d < Dim; ++d) y[d] = box.shifted(all.x[Dim * k + d], s, d);
      for (int i = 0; i < P.n_owned; ++i) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) r2 += (x(i, d) - y[d]) * (x(i, d) - y[d]);
        if (r2 < cutoff * cutoff) {
          need.insert({all.gid[k], s});
          break;
        }
      }
    }
  return need;
}

template <int Dim> void checkHalo(const Box<Dim>& box, const Kokkos::Array<int, Dim>& m, double cutoff) {
  auto P = IsphTest::partitionedLattice<Dim>(world(), box, m, 0.4);
  const auto all = gatherOwned(P);
  Halo<Dim> halo(world(), box);
  halo.build(P, cutoff);
  const auto need = requiredGhosts(box, all, P, cutoff);
  std::map<GO, int> owner_of;
  std::map<GO, std::vector<double>> x_of;
  for (std::size_t k = 0; k < all.gid.size(); ++k) {
    owner_of[all.gid[k]] = all.rank[k];
    x_of[all.gid[k]] = std::vector<double>(all.x.begin() + Dim * k, all.x.begin() + Dim * (k + 1));
  }
  auto x = host(P.x);
  auto gid = host(P.gid);
  auto owner = host(P.owner);
  auto shift = host(halo.ghostShift());
  std::set<std::pair<GO, int>> have;
  std::tuple<int, GO, int> previous{-1, -1, -1};
  ASSERT_EQ(halo.numGhosts(), P.n_ghost);
  for (int k = 0; k < P.n_ghost; ++k) {
    const int i = P.n_owned + k;
    const GO g = gid(i);
    EXPECT_TRUE(have.insert({g, shift(k)}).second) << "ghost twice: gid " << g;
    EXPECT_EQ(owner(i), owner_of.at(g)) << "ghost owner";
    for (int d = 0; d < Dim; ++d) EXPECT_EQ(x(i, d), box.shifted(x_of.at(g)[d], shift(k), d)) << "ghost position";
    const std::tuple<int, GO, int> key{owner(i), g, shift(k)};
    EXPECT_LT(previous, key) << "ghosts in (owner, gid, image) order";
    previous = key;
  }
  std::vector<std::pair<GO, int>> missing, extra;
  std::set_difference(need.begin(), need.end(), have.begin(), have.end(), std::back_inserter(missing));
  std::set_difference(have.begin(), have.end(), need.begin(), need.end(), std::back_inserter(extra));
  EXPECT_TRUE(missing.empty()) << missing.size() << " required ghosts missing on rank " << myRank();
  EXPECT_TRUE(extra.empty()) << extra.size() << " ghosts not needed on rank " << myRank();
  // ghosts follow their owners on update
  const auto u = P.u;
  const auto g = P.gid;
  Kokkos::parallel_for(
      "Isph::Test::tag", Kokkos::RangePolicy<ExecSpace>(0, P.size()), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < Dim; ++d) u(i, d) = i < P.n_owned ? IsphTest::tagU(g(i), d) : -1.0;
      });
  halo.update(P.u);
  auto hu = host(P.u);
  for (int i = P.n_owned; i < P.size(); ++i)
    for (int d = 0; d < Dim; ++d) ASSERT_EQ(hu(i, d), IsphTest::tagU(gid(i), d));
}

/// Operators on the distributed set, and the same on one rank (MPI_COMM_SELF, all particles).
template <int Dim> void checkOperators(const Box<Dim>& box, const Kokkos::Array<int, Dim>& m) {
  const double dx = box.length(0) / m[0];
  const WendlandC2<Dim> w(1.5 * dx);
  const double skin = 0.2 * dx;
  struct Result {
    std::map<GO, std::vector<double>> row;
  };
  auto run = [&](MPI_Comm comm) {
    auto P = IsphTest::partitionedLattice<Dim>(comm, box, m, 0.25);
    Discretization<Dim, WendlandC2<Dim>> disc(comm, box, w, skin);
    disc.rebuild(P);
    disc.refresh(P);
    ScalarView<MemSpace> f("Isph::Test::f", P.size());
    const auto x = P.x;
    const auto u = P.u;
    Kokkos::parallel_for(
        "Isph::Test::field", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i) {
          double s = 1.0;
          for (int d = 0; d < Dim; ++d) s *= Kokkos::Experimental::sin(2.0 * M_PI * x(i, d) / box.length(d) + d);
          f(i) = s;
          for (int d = 0; d < Dim; ++d) u(i, d) = Kokkos::Experimental::cos(2.0 * M_PI * x(i, (d + 1) % Dim) / box.length(d));
        });
    disc.halo().update(f);
    disc.halo().update(P.u);
    PointView<Dim, MemSpace> grad("Isph::Test::grad", P.n_owned);
    ScalarView<MemSpace> lap("Isph::Test::lap", P.n_owned), div("Isph::Test::div", P.n_owned);
    ScalarView<MemSpace> coeff("Isph::Test::coeff", disc.neighbors().numPairs());
    disc.gradient(P, f, grad);
    disc.laplacian(P, f, lap);
    disc.divergence(P, P.u, div);
    disc.laplacianRows(P, coeff);
    auto hg = host(grad);
    auto hl = host(lap);
    auto hd = host(div);
    auto hV = host(P.volume);
    auto hG = host(disc.G());
    auto hL = host(disc.L());
    auto gid = host(P.gid);
    auto hc = host(coeff);
    auto off = host(disc.neighbors().offset);
    auto idx = host(disc.neighbors().index);
    auto hf = host(f);
    Result r;
    for (int i = 0; i < P.n_owned; ++i) {
      std::vector<double> v{hV(i), hl(i), hd(i)};
      for (int a = 0; a < Dim; ++a) {
        v.push_back(hg(i, a));
        for (int b = 0; b < Dim; ++b) {
          v.push_back(hG(i, a, b));
          v.push_back(hL(i, a, b));
        }
      }
      double row = 0.0;  // the assembled row applied to f
      for (size_t k = off(i); k < off(i + 1); ++k) row += hc(k) * hf(idx(k));
      v.push_back(row);
      r.row[gid(i)] = v;
    }
    return r;
  };
  const Result distributed = run(world());
  const Result one = run(MPI_COMM_SELF);
  std::vector<double> scale(distributed.row.begin()->second.size(), 0.0);
  for (const auto& kv : one.row)
    for (std::size_t c = 0; c < kv.second.size(); ++c) scale[c] = std::max(scale[c], std::abs(kv.second[c]));
  double worst = 0.0;
  for (const auto& kv : distributed.row) {
    const auto& ref = one.row.at(kv.first);
    for (std::size_t c = 0; c < ref.size(); ++c) worst = std::max(worst, std::abs(kv.second[c] - ref[c]) / scale[c]);
  }
  EXPECT_LT(worst, 1e-12) << "distributed vs one-rank operators";
  // the row applied to f is the Laplacian (last entry vs entry 1)
  for (const auto& kv : distributed.row) EXPECT_NEAR(kv.second.back(), kv.second[1], 1e-10 * scale[1]);
}

}  // namespace

TEST(Distributed, MigrationConservesParticlesAndFields2D) {
  checkMigration<2>(Box<2>{{0.0, 0.0}, {2.0, 1.0}, {true, true}}, {40, 20});
}
TEST(Distributed, MigrationConservesParticlesAndFields3D) {
  checkMigration<3>(Box<3>{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true}}, {12, 12, 12});
}
TEST(Distributed, HaloHasExactlyTheNeededGhosts2D) {
  checkHalo<2>(Box<2>{{0.0, 0.0}, {2.0, 1.0}, {true, true}}, {40, 20}, 0.16);
  checkHalo<2>(Box<2>{{0.0, 0.0}, {1.0, 1.0}, {false, true}}, {24, 24}, 0.13);  // a wall direction: no images there
}
TEST(Distributed, HaloHasExactlyTheNeededGhosts3D) {
  checkHalo<3>(Box<3>{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true}}, {12, 12, 12}, 0.26);
}
TEST(Distributed, OperatorsEqualOneRank2D) {
  checkOperators<2>(Box<2>{{0.0, 0.0}, {2.0, 1.0}, {true, true}}, {48, 24});
}
TEST(Distributed, OperatorsEqualOneRank3D) {
  checkOperators<3>(Box<3>{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true}}, {14, 14, 14});
}
