// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Test set-up: a perturbed lattice whose points start on ranks by gid modulo the rank
/// count (so that partitioning and migration have real work), then are partitioned and migrated.
#include <kernels/Lattice.hpp>
#include <src/Migration.hpp>
#include <src/Partitioner.hpp>

namespace IsphTest {

/// Field values that identify a particle, to check that migration carries every field.
KOKKOS_INLINE_FUNCTION double tagU(Isph::GO g, int d) { return 10.0 * static_cast<double>(g) + d; }
KOKKOS_INLINE_FUNCTION double tagP(Isph::GO g) { return -static_cast<double>(g); }

template <int Dim> Isph::Particles<Dim> scatteredLattice(MPI_Comm comm, const Isph::Box<Dim>& box, const Kokkos::Array<int, Dim>& m, double chi) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  long long total = 1;
  for (int d = 0; d < Dim; ++d) total *= m[d];
  const int n = static_cast<int>(total / size + (rank < total % size ? 1 : 0));
  Isph::Particles<Dim> P;
  P.reserve(n);
  P.n_owned = n;
  const auto x = P.x, u = P.u;
  const auto p = P.p, V = P.volume;
  const auto gid = P.gid;
  const auto kind = P.kind, owner = P.owner;
  Kokkos::parallel_for("Isph::Test::scatteredLattice", Kokkos::RangePolicy<Isph::ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
    const Isph::GO g = static_cast<Isph::GO>(i) * size + rank;
    for (int d = 0; d < Dim; ++d) {
      x(i, d) = Isph::latticeCoordinate<Dim>(box, m, chi, 3, g, d);
      u(i, d) = tagU(g, d);
    }
    p(i) = tagP(g);
    V(i) = 0.5 * static_cast<double>(g);
    gid(i) = g;
    kind(i) = static_cast<int>(g % 2);
    owner(i) = rank;
  });
  return P;
}

template <int Dim> Isph::Particles<Dim> partitionedLattice(MPI_Comm comm, const Isph::Box<Dim>& box, const Kokkos::Array<int, Dim>& m, double chi) {
  auto P = scatteredLattice<Dim>(comm, box, m, chi);
  const auto dest = Isph::partition(comm, P);
  Isph::migrate(comm, P, dest);
  return P;
}

} // namespace IsphTest
