// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The two implicit systems of the projection step on one sparsity pattern: Helmholtz
/// (I - c L) for all velocity components at once, and the pressure-increment Poisson system -L,
/// as Tpetra matrices filled in place by Kokkos kernels, solved by Belos (GMRES by default) with
/// MueLu smoothed aggregation. Tpetra, Belos and MueLu stay behind this interface (one .cpp).
#include "MatrixPattern.hpp"
#include <Teuchos_ParameterList.hpp>
#include <memory>
#include <mpi.h>
#include <string>

namespace Isph {

/// n_owned x columns, the layout Tpetra::MultiVector uses.
using ColumnsView = Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace>;

struct SolveStats {
  int iterations = 0;
  double achieved_tolerance = 0.0;
  bool converged = true;
  double setup_seconds = 0.0;  ///< preconditioner build or refresh
  double solve_seconds = 0.0;
};

class LinearSystems {
public:
  /// `helmholtz` and `poisson` hold, each: solver (GMRES|CG), Belos and MueLu sublists (passed
  /// to the libraries as given) and preconditioner.reuse (refresh|keep|rebuild).
  LinearSystems(MPI_Comm comm, const Teuchos::ParameterList& helmholtz, const Teuchos::ParameterList& poisson);
  ~LinearSystems();
  LinearSystems(const LinearSystems&) = delete;
  LinearSystems& operator=(const LinearSystems&) = delete;

  /// A new pattern (after a neighbour rebuild): maps, Import (from the known ghost owners, no
  /// directory lookup), graph and matrices; the next solves build fresh preconditioners.
  /// `pin_row`: local row of the Poisson system replaced by delta p = 0 (-1: none), which
  /// removes the constant null space of a fully periodic box.
  void setPattern(const MatrixPattern& pattern, const ColumnsView& coordinates, int pin_row);

  /// A_H = I - c L, L given as corrected-Laplacian rows on the neighbour list's entries.
  void fillHelmholtz(const Kokkos::View<const double*, MemSpace>& laplacian_rows, double c);
  /// A_P = -L (pinned row: identity).
  void fillPoisson(const Kokkos::View<const double*, MemSpace>& laplacian_rows);

  /// y = A_H x (owned rows; ghosts are imported by Tpetra).
  void applyHelmholtz(const ColumnsView& x, const ColumnsView& y);
  /// Solves A x = b; x holds the initial guess on entry.
  SolveStats solveHelmholtz(const ColumnsView& b, const ColumnsView& x);
  SolveStats solvePoisson(const ColumnsView& b, const ColumnsView& x);

  int pinnedRow() const { return pin_row_; }
  /// Levels and nonzeros of the last Poisson preconditioner (for reports).
  std::string poissonHierarchySummary() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int pin_row_ = -1;
};

} // namespace Isph
