// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Test set-up: a perturbed lattice whose points start on ranks by gid modulo the rank
/// count (so that partitioning and migration have real work), tagged so that every field can
/// be checked after migration, then partitioned and migrated.
#include <src/LatticeParticles.hpp>
#include <src/Migration.hpp>
#include <src/Partitioner.hpp>

namespace IsphTest {

KOKKOS_INLINE_FUNCTION double tagU(Isph::GO g, int d) {
  return 10.0 * static_cast<double>(g) + d;
}
KOKKOS_INLINE_FUNCTION double tagP(Isph::GO g) {
  return -static_cast<double>(g);
}

template <int Dim> Isph::Particles<Dim> scatteredLattice(MPI_Comm comm, const Isph::Box<Dim>& box, const Kokkos::Array<int, Dim>& m, double chi) {
  auto P = Isph::makeLatticeParticles<Dim>(comm, box, m, chi, 3, Isph::InitialLayout::RoundRobin);
  const auto u = P.u;
  const auto p = P.p, V = P.volume;
  const auto gid = P.gid;
  const auto kind = P.kind;
  Kokkos::parallel_for(
      "Isph::Test::tag", Kokkos::RangePolicy<Isph::ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i) {
        const Isph::GO g = gid(i);
        for (int d = 0; d < Dim; ++d) u(i, d) = tagU(g, d);
        p(i) = tagP(g);
        V(i) = 0.5 * static_cast<double>(g);
        kind(i) = static_cast<int>(g % 2);
      });
  return P;
}

template <int Dim> Isph::Particles<Dim> partitionedLattice(MPI_Comm comm, const Isph::Box<Dim>& box, const Kokkos::Array<int, Dim>& m, double chi) {
  auto P = scatteredLattice<Dim>(comm, box, m, chi);
  const auto dest = Isph::partition(comm, P);
  Isph::migrate(comm, P, dest);
  return P;
}

}  // namespace IsphTest
