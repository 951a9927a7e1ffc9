// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The sparsity pattern of the implicit matrices, in two parts with two lifetimes.
/// Columns (at a neighbour rebuild, with the ghosts): one column per distinct particle, in Aztec
/// order (owned particles, then remote ghosts by owner and global id; a periodic image of an
/// owned particle is that particle's column), which fixes the Tpetra maps and Import until the
/// next rebuild. Rows (every step, from the pairs within the kernel support): the neighbour
/// list's entries mapped to their columns. The search sorts each row by column (ColumnKey), so
/// entry k of the neighbour list is entry k of the matrix, with no permutation to store or
/// apply. Kokkos only: the Tpetra side
/// (LinearSystems) wraps these Views without copying them.
#include "Particles.hpp"
#include <kernels/NeighborList.hpp>

namespace Isph {

struct MatrixColumns {
  int n_rows = 0;                             ///< owned particles
  int n_remote = 0;                           ///< columns of other ranks' particles
  Kokkos::View<int*, MemSpace> col;           ///< column of every particle (owned and ghost)
  Kokkos::View<GO*, MemSpace> column_gids;    ///< owned gids, then remote gids (Aztec order)
  Kokkos::View<int*, MemSpace> remote_owner;  ///< owner rank of each remote column
};

struct MatrixPattern {
  int n_rows = 0;
  Kokkos::View<size_t*, MemSpace> row_map;  ///< n_rows + 1 (the neighbour list's offsets)
  Kokkos::View<int*, MemSpace> entries;     ///< column indices, sorted within rows (a view of the first nnz of a buffer)
  Kokkos::View<size_t*, MemSpace> diag;     ///< position of each row's diagonal
  Kokkos::View<int*, MemSpace> buffer;      ///< storage of entries, with room to grow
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

/// A column for every particle: owned ones are their own; ghosts by (owner, gid).
template <int Dim> MatrixColumns matrixColumns(const Particles<Dim>& P, int my_rank) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const int n = P.n_owned, g = P.n_ghost;
  const auto gid = P.gid;
  const auto owner = P.owner;
  MatrixColumns mc;
  mc.n_rows = n;
  mc.col = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::col"), n + g);
  const auto col = mc.col;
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
  mc.n_remote = n_remote;
  mc.column_gids = Kokkos::View<GO*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::columnGids"), n + n_remote);
  mc.remote_owner = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::remoteOwner"), n_remote);
  const auto cg = mc.column_gids;
  const auto ro = mc.remote_owner;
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
  Kokkos::fence();
  return mc;
}

/// The sort key of a neighbour-list row that orders it by matrix column.
struct ColumnKey {
  Kokkos::View<int*, MemSpace> col;
  KOKKOS_INLINE_FUNCTION int operator()(int j) const { return col(j); }
};

/// The rows of the matrices for a (column-ordered) neighbour list: entry k is the list's entry k.
/// Writes into `mp`'s buffers, grown (by a sixteenth) only when the list outgrows them, or new
/// ones if `fresh` (a preconditioner still holds a matrix on the old pattern).
inline void fillMatrixPattern(const MatrixColumns& columns, const NeighborList<MemSpace>& list, MatrixPattern& mp, bool fresh = false) {
  const int n = list.n_rows;
  const size_t nnz = list.numPairs();
  mp.n_rows = n;
  if (fresh) {  // a copy of the offsets, which the next selection overwrites
    mp.row_map = Kokkos::View<size_t*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::rowMap"), n + 1);
    const auto from = list.offset, to = mp.row_map;
    Kokkos::parallel_for(
        "Isph::MatrixPattern::rowMap", Kokkos::RangePolicy<ExecSpace>(0, n + 1), KOKKOS_LAMBDA(int i) { to(i) = from(i); });
  } else {
    mp.row_map = list.offset;
  }
  if (fresh || static_cast<int>(mp.diag.extent(0)) != n) mp.diag = Kokkos::View<size_t*, MemSpace>("Isph::MatrixPattern::diag", n);
  if (fresh || mp.buffer.extent(0) < nnz)
    mp.buffer = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::MatrixPattern::entries"), nnz + nnz / 16);
  mp.entries = Kokkos::subview(mp.buffer, Kokkos::make_pair(size_t(0), nnz));
  const auto offset = list.offset;
  const auto index = list.index;
  const auto col = columns.col;
  const auto entries = mp.entries;
  const auto diag = mp.diag;
  Kokkos::parallel_for(
      "Isph::MatrixPattern::rows", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (size_t k = offset(i); k < offset(i + 1); ++k) {
          entries(k) = col(index(k));
          if (entries(k) == i) diag(i) = k;
        }
      });
  Kokkos::fence();
}

}  // namespace Isph
