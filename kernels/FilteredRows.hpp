// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A sparser matrix to build a preconditioner on: the rows of A without their weak
/// entries. An off-diagonal a_ik is kept when |a_ik| >= tol max_j |a_ij| (the row's strongest
/// off-diagonal: every row keeps at least one, so no row is left with a lumped zero diagonal);
/// each dropped entry is added to the diagonal (lumped), so row sums, and with them the constant
/// null space of a periodic Laplacian, are kept. The diagonal always stays, stored zeros never
/// (the pinned row keeps its diagonal alone). CSR in, CSR out, into storage the caller keeps.
#include "CountsToOffsets.hpp"
#include "Types.hpp"

namespace Isph {

namespace Detail {
template <class Offsets, class Values, class Diag>
KOKKOS_INLINE_FUNCTION double strongestOffDiagonal(const Offsets& offset, const Values& value, const Diag& diag, int i) {
  double m = 0.0;
  for (size_t k = offset(i); k < offset(i + 1); ++k) {
    const double a = k == diag(i) ? 0.0 : Kokkos::Experimental::fabs(value(k));
    m = a > m ? a : m;
  }
  return m;
}
/// The diagonal, and off-diagonals as strong as `limit` (stored zeros never).
KOKKOS_INLINE_FUNCTION bool keepEntry(double a, bool diagonal, double limit) {
  return diagonal || (a != 0.0 && Kokkos::Experimental::fabs(a) >= limit);
}
}  // namespace Detail

/// The offsets of the filtered rows of the CSR matrix (offset, value) whose diagonal entries sit
/// at `diag`, into out_offset (n + 1); returns the entries kept.
template <class ExecSpace, class Offsets, class Values>
size_t filteredCount(const ExecSpace& space, int n, const Offsets& offset, const Values& value,
                     const Kokkos::View<size_t*, typename ExecSpace::memory_space>& diag, double tol,
                     const Kokkos::View<size_t*, typename ExecSpace::memory_space>& out_offset) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  Kokkos::parallel_for(
      "Isph::FilteredRows::count", Policy(space, 0, n), KOKKOS_LAMBDA(int i) {
        const double limit = tol * Detail::strongestOffDiagonal(offset, value, diag, i);
        size_t c = 0;
        for (size_t k = offset(i); k < offset(i + 1); ++k) c += Detail::keepEntry(value(k), k == diag(i), limit) ? 1 : 0;
        out_offset(i) = c;
      });
  return countsToOffsets(space, "Isph::FilteredRows::scan", out_offset, n);
}

/// Fills the rows counted by filteredCount (the same arguments; out_column and out_value hold the
/// entries kept), dropped entries lumped onto the diagonal.
template <class ExecSpace, class Offsets, class Columns, class Values, class OutColumns, class OutValues>
void filteredFill(const ExecSpace& space, int n, const Offsets& offset, const Columns& column, const Values& value,
                  const Kokkos::View<size_t*, typename ExecSpace::memory_space>& diag, double tol,
                  const Kokkos::View<size_t*, typename ExecSpace::memory_space>& out_offset, const OutColumns& out_column, const OutValues& out_value) {
  Kokkos::parallel_for(
      "Isph::FilteredRows::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const double limit = tol * Detail::strongestOffDiagonal(offset, value, diag, i);
        size_t p = out_offset(i), d = p;
        double lumped = 0.0;
        for (size_t k = offset(i); k < offset(i + 1); ++k) {
          const bool keep = Detail::keepEntry(value(k), k == diag(i), limit);
          if (k == diag(i)) d = p;
          if (keep) {
            out_column(p) = column(k);
            out_value(p) = value(k);
            ++p;
          } else {
            lumped += value(k);
          }
        }
        out_value(d) += lumped;
      });
}

}  // namespace Isph
