// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Moves owned particles, with every field, to the ranks named for them; afterwards the
/// owned particles are sorted by global id and there are no ghosts (the halo is rebuilt next).
#include "ExchangePlan.hpp"
#include "Particles.hpp"
#include <Kokkos_Sort.hpp>
#include <vector>

namespace Isph {

/// One particle on the wire. Trivially copyable: sent as bytes.
template <int Dim> struct ParticleRecord {
  double x[Dim];
  double u[Dim];
  double p;
  double volume;
  GO gid;
  int kind;
};

/// The static data of a wall particle, sent with the same plan when the scene has walls.
template <int Dim> struct WallRecord {
  double depth;
  double slip;
  double normal[Dim];
};

/// The colour (multiphase scenes) sent with the same plan, in the received order; empty without it.
template <int Dim>
ScalarView<MemSpace> migrateColour(const Particles<Dim>& P, const ExchangePlan& plan, const Kokkos::View<int*, MemSpace>& offset,
                                   const Kokkos::View<int*, MemSpace>& slot, const Kokkos::View<const int*, MemSpace>& dest) {
  if (!P.hasColour()) return ScalarView<MemSpace>();
  ScalarView<MemSpace> send(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::colourSend"), P.n_owned);
  ScalarView<MemSpace> recv(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::colourRecv"), plan.numRecv());
  const auto colour = P.colour;
  Kokkos::parallel_for(
      "Isph::Migration::packColour", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i) { send(offset(dest(i)) + slot(i)) = colour(i); });
  Kokkos::fence();
  plan.forward(send.data(), recv.data(), sizeof(double));
  return recv;
}

template <int Dim> void migrate(MPI_Comm comm, Particles<Dim>& P, const Kokkos::View<const int*, MemSpace>& dest) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  using Record = ParticleRecord<Dim>;
  int nranks = 0;
  MPI_Comm_size(comm, &nranks);
  const int n = P.n_owned;

  // count per destination, then each particle's slot in the send buffer (grouped by destination)
  Kokkos::View<int*, MemSpace> count("Isph::Migration::count", nranks + 1);
  Kokkos::View<int*, MemSpace> slot(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::slot"), n);
  Kokkos::parallel_for(
      "Isph::Migration::count", Policy(0, n), KOKKOS_LAMBDA(int i) { slot(i) = Kokkos::atomic_fetch_add(&count(dest(i)), 1); });
  auto count_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), count);
  std::vector<int> send_count(count_host.data(), count_host.data() + nranks);
  Kokkos::parallel_scan(
      "Isph::Migration::offsets", Policy(0, nranks + 1), KOKKOS_LAMBDA(int q, int& sum, bool final) {
        const int c = count(q);
        if (final) count(q) = sum;
        sum += c;
      });
  Kokkos::View<Record*, MemSpace> send(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::send"), n);
  const auto x = P.x, u = P.u;
  const auto p = P.p, volume = P.volume;
  const auto gid = P.gid;
  const auto kind = P.kind;
  Kokkos::parallel_for(
      "Isph::Migration::pack", Policy(0, n), KOKKOS_LAMBDA(int i) {
        Record& r = send(count(dest(i)) + slot(i));
        for (int d = 0; d < Dim; ++d) {
          r.x[d] = x(i, d);
          r.u[d] = u(i, d);
        }
        r.p = p(i);
        r.volume = volume(i);
        r.gid = gid(i);
        r.kind = kind(i);
      });
  Kokkos::fence();

  const ExchangePlan plan(comm, send_count);
  const int m = plan.numRecv();
  Kokkos::View<Record*, MemSpace> recv(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::recv"), m);
  plan.forward(send.data(), recv.data(), sizeof(Record));
  const ScalarView<MemSpace> colour_recv = migrateColour(P, plan, count, slot, dest);
  const bool walls = P.hasWalls();
  Kokkos::View<WallRecord<Dim>*, MemSpace> wall_recv;
  if (walls) {
    Kokkos::View<WallRecord<Dim>*, MemSpace> wall_send(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::wallSend"), n);
    wall_recv = Kokkos::View<WallRecord<Dim>*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::wallRecv"), m);
    const auto depth = P.depth, slip = P.slip;
    const auto normal = P.normal;
    Kokkos::parallel_for(
        "Isph::Migration::packWalls", Policy(0, n), KOKKOS_LAMBDA(int i) {
          WallRecord<Dim>& r = wall_send(count(dest(i)) + slot(i));
          r.depth = depth(i);
          r.slip = slip(i);
          for (int d = 0; d < Dim; ++d) r.normal[d] = normal(i, d);
        });
    Kokkos::fence();
    plan.forward(wall_send.data(), wall_recv.data(), sizeof(WallRecord<Dim>));
  }

  // received order depends on the senders' thread timing: sort by global id to make it canonical
  Kokkos::View<GO*, MemSpace> keys(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::keys"), m);
  Kokkos::parallel_for(
      "Isph::Migration::keys", Policy(0, m), KOKKOS_LAMBDA(int k) { keys(k) = recv(k).gid; });
  Kokkos::View<int*, MemSpace> order(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Migration::order"), m);
  if (m > 1) {
    GO lo = 0, hi = 0;
    Kokkos::parallel_reduce(
        "Isph::Migration::keyRange", Policy(0, m), KOKKOS_LAMBDA(int k, GO& a) { a = keys(k) < a ? keys(k) : a; }, Kokkos::Min<GO>(lo));
    Kokkos::parallel_reduce(
        "Isph::Migration::keyRange", Policy(0, m), KOKKOS_LAMBDA(int k, GO& a) { a = keys(k) > a ? keys(k) : a; }, Kokkos::Max<GO>(hi));
    using Op = Kokkos::BinOp1D<Kokkos::View<GO*, MemSpace>>;
    Kokkos::BinSort<Kokkos::View<GO*, MemSpace>, Op> sorter(keys, Op(m, lo, hi > lo ? hi : lo + 1), true);
    sorter.create_permute_vector();
    const auto perm = sorter.get_permute_vector();
    Kokkos::parallel_for(
        "Isph::Migration::order", Policy(0, m), KOKKOS_LAMBDA(int k) { order(k) = perm(k); });
  } else {
    Kokkos::parallel_for(
        "Isph::Migration::order", Policy(0, m), KOKKOS_LAMBDA(int k) { order(k) = k; });
  }

  P.n_owned = 0;
  P.n_ghost = 0;
  P.reserve(m);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const auto X = P.x, U = P.u;
  const auto Pr = P.p, V = P.volume;
  const auto G = P.gid;
  const auto K = P.kind, O = P.owner;
  Kokkos::parallel_for(
      "Isph::Migration::unpack", Policy(0, m), KOKKOS_LAMBDA(int k) {
        const Record& r = recv(order(k));
        for (int d = 0; d < Dim; ++d) {
          X(k, d) = r.x[d];
          U(k, d) = r.u[d];
        }
        Pr(k) = r.p;
        V(k) = r.volume;
        G(k) = r.gid;
        K(k) = r.kind;
        O(k) = rank;
      });
  if (walls) {
    const auto depth = P.depth, slip = P.slip;
    const auto normal = P.normal;
    Kokkos::parallel_for(
        "Isph::Migration::unpackWalls", Policy(0, m), KOKKOS_LAMBDA(int k) {
          const WallRecord<Dim>& r = wall_recv(order(k));
          depth(k) = r.depth;
          slip(k) = r.slip;
          for (int d = 0; d < Dim; ++d) normal(k, d) = r.normal[d];
        });
  }
  if (P.hasColour()) {
    const auto colour = P.colour;
    Kokkos::parallel_for(
        "Isph::Migration::unpackColour", Policy(0, m), KOKKOS_LAMBDA(int k) { colour(k) = colour_recv(order(k)); });
  }
  Kokkos::fence();
  P.n_owned = m;
}

}  // namespace Isph
