// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The sparsity pattern of the implicit matrices, from the owned rows' neighbour list:
/// column indices in Aztec order (owned particles, then remote ghosts by owner and global id;
/// a periodic image of an owned particle is that particle's column), rows sorted by column, and
/// for each neighbour-list entry the slot its coefficient goes to. Kokkos only: the Tpetra side
/// (LinearSystems) wraps these Views without copying them.
#include "Particles.hpp"
#include <kernels/NeighborList.hpp>

namespace Isph {

struct MatrixPattern {
  int n_rows = 0;                             ///< owned particles
  Kokkos::View<size_t*, MemSpace> row_map;    ///< n_rows + 1
  Kokkos::View<int*, MemSpace> entries;       ///< column indices, sorted within rows
  Kokkos::View<size_t*, MemSpace> slot;       ///< neighbour-list entry k -> position in entries
  Kokkos::View<size_t*, MemSpace> diag;       ///< position of each row's diagonal
  Kokkos::View<GO*, MemSpace> column_gids;    ///< owned gids, then remote gids (Aztec order)
  Kokkos::View<int*, MemSpace> remote_owner;  ///< owner rank of each remote column
  int n_remote = 0;
};

namespace Detail {
/// Index of g in the sorted v[0, n), or -1.
KOKKOS_INLINE_FUNCTION int findSorted(const Kokkos::View<GO*, MemSpace>& v, int n, GO g) {
  int lo = 0, hi = n - 1;
  while (lo <= hi) {
    const int mid = (lo + hi) / 2;
    if (v(mid) == g) return mid;
    if (v(mid) < g)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return -1;
}
}  // namespace Detail

template <int Dim> MatrixPattern makeMatrixPattern(const Particles<Dim>& P, const NeighborList<MemSpace>& list, int my_rank) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const int n = P.n_owned, g = P.n_ghost;
  const auto gid = P.gid;
  const auto owner = P.owner;
  MatrixPattern mp;
  mp.n_rows = n;

  // 1. a column for every particle: owned ones are their own; ghosts by (owner, gid)
  Kokkos::View<int*, MemSpace> col(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::col"), n + g);
  Kokkos::View<int*, MemSpace> first(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::first"), g);
  Kokkos::parallel_for(
      "Isph::MatrixPattern::owned", Policy(0, n), KOKKOS_LAMBDA(int i) { col(i) = i; });
  Kokkos::parallel_for(
      "Isph::MatrixPattern::firstOfRun", Policy(0, g), KOKKOS_LAMBDA(int k) {
        const int i = n + k;
        first(k) = owner(i) != my_rank && (k == 0 || gid(i - 1) != gid(i) || owner(i - 1) != owner(i)) ? 1 : 0;
      });
  int n_remote = 0;
  Kokkos::parallel_scan(
      "Isph::MatrixPattern::remoteScan", Policy(0, g),
      KOKKOS_LAMBDA(int k, int& sum, bool final) {
        sum += first(k);
        if (final) first(k) = sum;  // inclusive count of remote columns up to k
      },
      n_remote);
  mp.n_remote = n_remote;
  mp.column_gids = Kokkos::View<GO*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::columnGids"), n + n_remote);
  mp.remote_owner = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::remoteOwner"), n_remote);
  const auto cg = mp.column_gids;
  const auto ro = mp.remote_owner;
  Kokkos::parallel_for(
      "Isph::MatrixPattern::ownedGids", Policy(0, n), KOKKOS_LAMBDA(int i) { cg(i) = gid(i); });
  Kokkos::parallel_for(
      "Isph::MatrixPattern::ghostColumns", Policy(0, g), KOKKOS_LAMBDA(int k) {
        const int i = n + k;
        if (owner(i) == my_rank) {
          col(i) = Detail::findSorted(gid, n, gid(i));  // periodic image of an owned particle
        } else {
          const int r = first(k) - 1;
          col(i) = n + r;
          const bool starts = k == 0 || gid(i - 1) != gid(i) || owner(i - 1) != owner(i);
          if (starts) {
            cg(n + r) = gid(i);
            ro(r) = owner(i);
          }
        }
      });

  // 2. rows in column order; slot maps each neighbour entry to its sorted position
  const size_t nnz = list.numPairs();
  mp.row_map = Kokkos::View<size_t*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::rowMap"), n + 1);
  mp.entries = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::entries"), nnz);
  mp.slot = Kokkos::View<size_t*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::slot"), nnz);
  mp.diag = Kokkos::View<size_t*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::diag"), n);
  Kokkos::View<size_t*, MemSpace> from(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::from"), nnz);
  const auto offset = list.offset;
  const auto index = list.index;
  const auto row_map = mp.row_map;
  const auto entries = mp.entries;
  const auto slot = mp.slot;
  const auto diag = mp.diag;
  Kokkos::parallel_for(
      "Isph::MatrixPattern::rowMap", Policy(0, n + 1), KOKKOS_LAMBDA(int i) { row_map(i) = offset(i); });
  Kokkos::parallel_for(
      "Isph::MatrixPattern::sortRows", Policy(0, n), KOKKOS_LAMBDA(int i) {
        const size_t b = offset(i), e = offset(i + 1);
        for (size_t k = b; k < e; ++k) {  // insertion sort: rows are nearly sorted already
          const int c = col(index(k));
          size_t p = k;
          while (p > b && entries(p - 1) > c) {
            entries(p) = entries(p - 1);
            from(p) = from(p - 1);
            --p;
          }
          entries(p) = c;
          from(p) = k;
        }
        for (size_t p = b; p < e; ++p) {
          slot(from(p)) = p;
          if (entries(p) == i) diag(i) = p;
        }
      });
  Kokkos::fence();
  return mp;
}

}  // namespace Isph
