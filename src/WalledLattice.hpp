// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Fluid and wall particles on one lattice of spacing dx filling the simulation box: a site
/// outside every solid is fluid, a site inside a solid within `thickness` of its surface is a
/// wall particle (depth, normal, velocity and slip of that solid), or an inflow or outflow particle
/// if that solid is an open boundary's plane (Solid::kind); deeper sites are left out.
/// Created in parallel: each rank classifies a block of sites; fluid ids come first (0 ... Nf - 1),
/// wall ids after them, both numbered in site order across ranks.
#include "Geometry.hpp"
#include "Particles.hpp"
#include <kernels/WallMirror.hpp>
#include <mpi.h>
#include <stdexcept>

namespace Isph {

struct WalledCounts {
  long long fluid = 0, wall = 0;
};

/// `fluid_box`: where fluid may be (the box less its wall layers along non-periodic directions);
/// a fluid site outside it is an error (a non-periodic face without a solid).
template <int Dim>
Particles<Dim> makeWalledParticles(MPI_Comm comm, const Box<Dim>& box, const Box<Dim>& fluid_box, const Kokkos::Array<int, Dim>& m, double dx, double thickness,
                                   const Geometry<Dim>& geometry, WalledCounts& counts) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  long long total = 1;
  for (int d = 0; d < Dim; ++d) total *= m[d];
  const long long first = total * rank / size, last = total * (rank + 1) / size;
  const int n = static_cast<int>(last - first);
  auto site = KOKKOS_LAMBDA(long long s, double(&x)[Dim]) {
    for (int d = 0; d < Dim; ++d) {
      x[d] = box.lo[d] + (static_cast<double>(s % m[d]) + 0.5) * dx;
      s /= m[d];
    }
  };
  // 0 fluid, 1 a boundary particle (wall, inflow or outflow: the solid says), 2 left out, 3 fluid where there should be a wall
  Kokkos::View<int*, MemSpace> cls("Isph::WalledLattice::class", n);
  Kokkos::parallel_for(
      "Isph::WalledLattice::classify", Policy(0, n), KOKKOS_LAMBDA(int i) {
        double x[Dim];
        site(first + i, x);
        const SurfacePoint<Dim> sp = geometry.nearest(x);
        int c = sp.distance > 0.0 ? 0 : (sp.distance > -thickness ? 1 : 2);
        if (c == 0)
          for (int d = 0; d < Dim; ++d)
            if (!fluid_box.periodic[d] && (x[d] < fluid_box.lo[d] || x[d] > fluid_box.hi[d])) c = 3;
        cls(i) = c;
      });
  long long local[3] = {0, 0, 0};
  Kokkos::parallel_reduce(
      "Isph::WalledLattice::countFluid", Policy(0, n), KOKKOS_LAMBDA(int i, long long& a) { a += cls(i) == 0; }, local[0]);
  Kokkos::parallel_reduce(
      "Isph::WalledLattice::countWall", Policy(0, n), KOKKOS_LAMBDA(int i, long long& a) { a += cls(i) == 1; }, local[1]);
  Kokkos::parallel_reduce(
      "Isph::WalledLattice::countBad", Policy(0, n), KOKKOS_LAMBDA(int i, long long& a) { a += cls(i) == 3; }, local[2]);
  long long global[3], before[3] = {0, 0, 0};
  MPI_Allreduce(local, global, 3, MPI_LONG_LONG, MPI_SUM, comm);
  MPI_Exscan(local, before, 3, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) before[0] = before[1] = before[2] = 0;
  if (global[2] > 0)
    throw std::invalid_argument(std::to_string(global[2]) + " fluid sites lie beyond a non-periodic face of the domain: that face needs a solid (a plane)");
  counts.fluid = global[0];
  counts.wall = global[1];

  Particles<Dim> P;
  P.reserve(static_cast<int>(local[0] + local[1]));
  P.enableWalls();
  P.n_owned = static_cast<int>(local[0] + local[1]);
  Kokkos::View<int*, MemSpace> slot("Isph::WalledLattice::slot", n);
  const long long nf_local = local[0];
  constexpr long long high = 1LL << 32;  // one scan counts both: fluid in the low bits, walls in the high
  Kokkos::parallel_scan(
      "Isph::WalledLattice::slots", Policy(0, n), KOKKOS_LAMBDA(int i, long long& sum, bool final) {
        if (final) slot(i) = cls(i) == 0 ? static_cast<int>(sum % high) : static_cast<int>(nf_local + sum / high);
        sum += cls(i) == 0 ? 1 : (cls(i) == 1 ? high : 0);
      });
  const auto x = P.x, u = P.u, normal = P.normal;
  const auto p = P.p, V = P.volume, depth = P.depth, slip = P.slip;
  const auto gid = P.gid;
  const auto kind = P.kind, owner = P.owner;
  const auto solids = geometry.solids();
  const long long fluid_first = before[0], wall_first = global[0] + before[1];
  double cell = 1.0;
  for (int d = 0; d < Dim; ++d) cell *= dx;
  Kokkos::parallel_for(
      "Isph::WalledLattice::fill", Policy(0, n), KOKKOS_LAMBDA(int i) {
        const int c = cls(i);
        if (c > 1) return;
        const int k = slot(i);
        double xi[Dim];
        site(first + i, xi);
        const SurfacePoint<Dim> sp = geometry.nearest(xi);
        const double factor = c == 1 ? solids(sp.solid).template profileFactor<Dim>(xi) : 0.0;  // walls, plug inflow: 1
        for (int d = 0; d < Dim; ++d) {
          x(k, d) = xi[d];
          u(k, d) = c == 1 ? factor * solids(sp.solid).velocity[d] : 0.0;
          normal(k, d) = c == 1 ? sp.normal[d] : 0.0;
        }
        p(k) = 0.0;
        V(k) = cell;  // walls keep the lattice volume; fluid volumes are computed every step
        depth(k) = c == 1 ? -sp.distance : 0.0;
        const int boundary = c == 1 ? solids(sp.solid).kind : static_cast<int>(Kind::Fluid);
        slip(k) = boundary == static_cast<int>(Kind::Wall) ? solids(sp.solid).slip : (c == 1 ? WallMirror::open : -1.0);
        gid(k) = c == 0 ? static_cast<GO>(fluid_first + k) : static_cast<GO>(wall_first + (k - nf_local));
        kind(k) = boundary;
        owner(k) = rank;
      });
  return P;
}

}  // namespace Isph
