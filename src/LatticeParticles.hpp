// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Fluid particles on a (perturbed) lattice filling a box, created in parallel: each rank
/// makes its share of global ids, each particle's position a function of its id alone.
#include "Particles.hpp"
#include <kernels/Lattice.hpp>
#include <mpi.h>

namespace Isph {

enum class InitialLayout {
  Blocks,      ///< rank r holds a contiguous range of ids (lattice rows: a poor partition)
  RoundRobin,  ///< id g starts on rank g mod P (every particle must move: a test of migration)
};

template <int Dim>
Particles<Dim> makeLatticeParticles(MPI_Comm comm, const Box<Dim>& box, const Kokkos::Array<int, Dim>& m, double chi, std::uint64_t seed,
                                    InitialLayout layout) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  long long total = 1;
  for (int d = 0; d < Dim; ++d) total *= m[d];
  const long long base = total / size, extra = total % size;
  const int n = static_cast<int>(base + (rank < extra ? 1 : 0));
  const long long first = rank * base + (rank < extra ? rank : extra);
  Particles<Dim> P;
  P.reserve(n);
  P.n_owned = n;
  const auto x = P.x, u = P.u;
  const auto p = P.p, V = P.volume;
  const auto gid = P.gid;
  const auto kind = P.kind, owner = P.owner;
  const bool blocks = layout == InitialLayout::Blocks;
  Kokkos::parallel_for(
      "Isph::LatticeParticles", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        const GO g = blocks ? static_cast<GO>(first + i) : static_cast<GO>(i) * size + rank;
        for (int d = 0; d < Dim; ++d) {
          x(i, d) = latticeCoordinate<Dim>(box, m, chi, seed, g, d);
          u(i, d) = 0.0;
        }
        p(i) = 0.0;
        V(i) = 0.0;
        gid(i) = g;
        kind(i) = static_cast<int>(Kind::Fluid);
        owner(i) = rank;
      });
  return P;
}

}  // namespace Isph
