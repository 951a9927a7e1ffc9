// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief One scalar implicit system on the discretization's columns and pattern (a physics
/// piece's: the Poisson-Boltzmann Newton system), on Trilinos like LinearSystems (Tpetra matrix
/// whose values a kernel writes in place, Belos, MueLu) behind a pimpl: src/ScalarSystem.cpp.
#include "LinearSystems.hpp"

namespace Isph {

class ScalarSystem {
public:
  /// `name` names the deck's sublist solver.NAME in messages; `p` holds solver, preconditioner,
  /// Belos and MueLu as LinearSystems' systems do (systemSettings()).
  ScalarSystem(MPI_Comm comm, const std::string& name, const Teuchos::ParameterList& p);
  ~ScalarSystem();
  ScalarSystem(const ScalarSystem&) = delete;
  ScalarSystem& operator=(const ScalarSystem&) = delete;

  /// New columns (after a neighbour rebuild): maps and Import; the next solve builds a fresh preconditioner.
  void setColumns(const MatrixColumns& columns, const ColumnsView& coordinates);
  /// The matrix on a new pattern of the current columns, its values uninitialised.
  void setPattern(const MatrixPattern& pattern);
  /// The matrix's values (entry k of the pattern), open for a kernel to write; filled() closes them.
  Kokkos::View<double*, MemSpace> values();
  /// The values are written: the matrix is complete, its preconditioner refreshed (or rebuilt,
  /// as preconditioner.reuse says) at the next solve.
  void filled();
  /// Solves A x = b; x holds the initial guess on entry.
  SolveStats solve(const ColumnsView& b, const ColumnsView& x);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace Isph
