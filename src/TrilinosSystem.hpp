// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief One implicit system on Trilinos: its Tpetra matrix, the matrix its preconditioner is
/// built on, the MueLu hierarchy (built, refreshed or applied as it is) and the Belos solver.
/// Private to src/LinearSystems.cpp (the only translation unit that pays for these headers).
#include "LinearSystems.hpp"
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosSolverFactory_Tpetra.hpp>
#include <BelosTpetraAdapter.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <MueLu_Hierarchy.hpp>
#include <MueLu_Level.hpp>
#include <MueLu_TpetraOperator.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <cmath>
#include <limits>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <string>
#include <vector>
#include <type_traits>

namespace Isph::Trilinos {
using SC = double;
using LO = int;
using NO = Tpetra::Map<>::node_type;
using map_t = Tpetra::Map<LO, GO, NO>;
using graph_t = Tpetra::CrsGraph<LO, GO, NO>;
using matrix_t = Tpetra::CrsMatrix<SC, LO, GO, NO>;
using mv_t = Tpetra::MultiVector<SC, LO, GO, NO>;
using op_t = Tpetra::Operator<SC, LO, GO, NO>;
using import_t = Tpetra::Import<LO, GO, NO>;
using prec_t = MueLu::TpetraOperator<SC, LO, GO, NO>;
using problem_t = Belos::LinearProblem<SC, mv_t, op_t>;
using solver_t = Belos::SolverManager<SC, mv_t, op_t>;
static_assert(std::is_same<GO, map_t::global_ordinal_type>::value, "particle ids are Tpetra's global ordinals");
static_assert(std::is_same<MemSpace, map_t::device_type::memory_space>::value, "particle Views live where Tpetra's do");

/// Copies between our Views and a MultiVector's own storage, as a kernel (not a deep_copy).
inline void copyIn(const ColumnsView& from, mv_t& to) {
  auto v = to.getLocalViewDevice(Tpetra::Access::OverwriteAll);
  const int n = static_cast<int>(from.extent(0)), m = static_cast<int>(from.extent(1));
  Kokkos::parallel_for(
      "Isph::LinearSystems::copyIn", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < m; ++c) v(i, c) = from(i, c);
      });
}
inline void copyOut(const mv_t& from, const ColumnsView& to) {
  auto v = from.getLocalViewDevice(Tpetra::Access::ReadOnly);
  const int n = static_cast<int>(to.extent(0)), m = static_cast<int>(to.extent(1));
  Kokkos::parallel_for(
      "Isph::LinearSystems::copyOut", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < m; ++c) to(i, c) = v(i, c);
      });
}

/// What a Trilinos exception's text says went wrong: its last lines, joined, back to a
/// parameter-list dump ("{", "}" or quoted lines) or about 200 characters, without Teuchos'
/// "file:line:" and "Throw number = N" lines (a text may end with them); a text of nothing else
/// as it is.
inline std::string exceptionSummary(const std::string& what) {
  std::vector<std::string> lines(1);
  for (const char c : what) {
    if (c == '\n')
      lines.emplace_back();
    else
      lines.back().push_back(c);
  }
  std::string out;
  for (auto l = lines.rbegin(); l != lines.rend() && out.size() < 200; ++l) {
    const auto first = l->find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string line = l->substr(first);
    const bool where = line.back() == ':' && (line.find(".hpp:") != std::string::npos || line.find(".cpp:") != std::string::npos);
    if (where || line.rfind("Throw number", 0) == 0) continue;
    if (line[0] == '"' || line[0] == '{' || line[0] == '}') break;
    out = out.empty() ? line : line + " / " + out;
  }
  if (out.empty()) out = what;  // nothing but locations and numbers: the text as it is
  return out.size() > 400 ? out.substr(out.size() - 400) : out;
}

/// The row and column maps and the Import of a rebuild's columns (the halo knows every ghost's
/// owner: no directory lookup).
struct Maps {
  Teuchos::RCP<const map_t> row, col;
  Teuchos::RCP<const import_t> importer;
};
inline Maps makeMaps(const MatrixColumns& columns, const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  const auto INV = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  const int n = columns.n_rows;
  Kokkos::View<const GO*, map_t::device_type> owned(columns.column_gids.data(), n);
  Kokkos::View<const GO*, map_t::device_type> cols(columns.column_gids.data(), n + columns.n_remote);
  Maps m;
  m.row = Teuchos::rcp(new map_t(INV, owned, 0, comm));
  m.col = Teuchos::rcp(new map_t(INV, cols, 0, comm));
  auto owners = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), columns.remote_owner);
  Teuchos::Array<int> remote_pids(owners.data(), owners.data() + columns.n_remote);
  m.importer = Teuchos::rcp(new import_t(m.row, m.col, remote_pids));
  return m;
}
/// The graph of a pattern on those maps, wrapping its Views.
inline Teuchos::RCP<const graph_t> makeGraph(const MatrixPattern& pattern, const Maps& m) {
  graph_t::local_graph_device_type local(pattern.entries, pattern.row_map);
  return Teuchos::rcp(new graph_t(local, m.row, m.col, m.row, m.row, m.importer, Teuchos::null));
}

struct System {
  std::string name;
  SystemSettings settings;
  Teuchos::RCP<Teuchos::ParameterList> belos, muelu;
  Teuchos::RCP<matrix_t> A;
  Teuchos::RCP<matrix_t> A_prec;  ///< what M is built on: A without its weak entries (settings.filter), or null (A)
  Kokkos::View<size_t*, MemSpace> filtered_offset;
  Kokkos::View<int*, MemSpace> filtered_column;
  Kokkos::View<double*, MemSpace> filtered_value;
  Teuchos::RCP<prec_t> M;
  Teuchos::RCP<problem_t> problem;
  Teuchos::RCP<solver_t> solver;
  Teuchos::RCP<mv_t> x, b;
  bool new_maps = true;   ///< a rebuild since the last solve: a new hierarchy
  int fills_skipped = 0;  ///< matrices since M was last put on its own (refresh_every: counted per fill, not per solve)
  bool stale = false;     ///< refresh_every > 1: A changed, A_prec and M not (the next solve applies M as it is)
  double scale = 1.0;     ///< A holds the system divided by this: the right-hand side is too, apply() multiplies

  System(const std::string& n, const Teuchos::ParameterList& p)
      : name(n), settings(systemSettings(n, p)), belos(Teuchos::rcp(new Teuchos::ParameterList(settings.belos))),
        muelu(Teuchos::rcp(new Teuchos::ParameterList(settings.muelu))) {}

  /// Lets go of the matrix, preconditioner and solver (new maps follow: a fresh hierarchy).
  void release() {
    new_maps = true;
    b = x = Teuchos::null;
    solver = Teuchos::null;
    problem = Teuchos::null;
    M = Teuchos::null;
    A = A_prec = Teuchos::null;
  }

  /// A kept hierarchy holds the matrix it was built on (maybe this step's): the next one needs
  /// its own storage.
  bool holdsMatrix() const { return settings.reuse == PreconditionerReuse::Keep; }
  /// Called once per new A: whether M goes onto it (its filtered copy) at the next solve;
  /// refresh_every > 1 skips all but every k-th (a solve repeated on the same A changes nothing).
  bool markNewMatrix() {
    stale = !(M.is_null() || new_maps || settings.reuse != PreconditionerReuse::Refresh) && ++fills_skipped < settings.refresh_every;
    if (!stale) fills_skipped = 0;
    return !stale;
  }

  /// A on a new graph with its values in `values`.
  void setMatrix(const Teuchos::RCP<const graph_t>& graph, const matrix_t::local_matrix_device_type::values_type& values) {
    A = Teuchos::rcp(new matrix_t(graph, values));
    A->fillComplete();
    problem = Teuchos::null;
  }

  /// A Trilinos exception (a breakdown in MueLu's setup or Belos) is a failed solve, reported
  /// with its message, not a crash.
  SolveStats solve(const ColumnsView& rhs, const ColumnsView& guess, const Teuchos::RCP<mv_t>& coordinates) {
    try {
      return trySolve(rhs, guess, coordinates);
    } catch (const std::exception& e) {
      SolveStats s;
      s.converged = false;
      s.message = exceptionSummary(e.what());
      M = Teuchos::null;  // rebuilt at the next solve
      problem = Teuchos::null;
      return s;
    }
  }

  SolveStats trySolve(const ColumnsView& rhs, const ColumnsView& guess, const Teuchos::RCP<mv_t>& coordinates) {
    SolveStats s;
    const int m = static_cast<int>(rhs.extent(1));
    if (b.is_null() || static_cast<int>(b->getNumVectors()) != m) {
      b = Teuchos::rcp(new mv_t(A->getRowMap(), m, false));
      x = Teuchos::rcp(new mv_t(A->getRowMap(), m, false));
      problem = Teuchos::null;
    }
    copyIn(rhs, *b);
    if (scale != 1.0) b->scale(1.0 / scale);
    copyIn(guess, *x);
    double t = MPI_Wtime();
    // a new hierarchy after a rebuild (new maps); between rebuilds each step has a new pattern
    // (the pairs within the support): keep the hierarchy, refresh it on the new A, or rebuild it
    const Teuchos::RCP<matrix_t> B = A_prec.is_null() ? A : A_prec;
    if (M.is_null() || new_maps || settings.reuse == PreconditionerReuse::Rebuild) {
      Teuchos::ParameterList ml(*muelu);
      ml.sublist("user data").set("Coordinates", coordinates);
      coarsenBeyondTheFineLevel(ml);
      M = MueLu::CreateTpetraPreconditioner(Teuchos::rcp_implicit_cast<op_t>(B), ml);
      problem = Teuchos::null;
      s.setup = SolveStats::Setup::Built;
    } else if (settings.reuse == PreconditionerReuse::Refresh && !stale) {  // the values change every step, the pattern too if particles move
      MueLu::ReuseTpetraPreconditioner(B, *M);
      s.setup = SolveStats::Setup::Refreshed;
    }
    new_maps = false;
    Kokkos::fence();
    s.setup_seconds = MPI_Wtime() - t;
    t = MPI_Wtime();
    if (problem.is_null()) {
      problem = Teuchos::rcp(new problem_t(A, x, b));
      problem->setRightPrec(M);
      if (solver.is_null()) solver = Belos::SolverFactory<SC, mv_t, op_t>().create(choiceName(settings.solver, krylovSolvers()), belos);
    }
    problem->setProblem(x, b);
    solver->setProblem(problem);
    const Belos::ReturnType ret = solver->solve();
    s.iterations = solver->getNumIters();
    s.achieved_tolerance = solver->achievedTol();
    s.loss_of_accuracy = solver->isLOADetected();
    if (ret != Belos::Converged && s.loss_of_accuracy) s.true_residual = trueResidual(*x, *b);
    s.converged = ret == Belos::Converged || (s.true_residual >= 0.0 && s.true_residual <= belos->get<double>("Convergence Tolerance"));
    copyOut(*x, guess);
    Kokkos::fence();
    s.solve_seconds = MPI_Wtime() - t;
    return s;
  }

  /// A matrix no larger than `coarse: max size` would be MueLu's only level, its KLU2 solve
  /// spread over every rank, which Amesos2 13.2 gets wrong (setCoarsestOnOneRank): with more
  /// than one rank and repartitioning on, one coarsening, whose level goes onto one rank.
  void coarsenBeyondTheFineLevel(Teuchos::ParameterList& ml) const {
    const auto rows = static_cast<long long>(A->getGlobalNumRows());
    if (A->getComm()->getSize() > 1 && parameterOr(ml, "repartition: enable", false) && parameterOr<std::string>(ml, "coarse: type", "") == "KLU2" &&
        parameterOr(ml, "max levels", 10) > 1 && rows <= parameterOr(ml, "coarse: max size", 2000))
      ml.set("coarse: max size", static_cast<int>(rows > 2 ? rows / 2 : 1));
  }

  /// Belos's GMRES returns Unconverged after a loss of accuracy (its implicit and explicit
  /// residuals disagreed on the way), whatever the residual it ends with; its achievedTol() is
  /// then its own estimate. The solution is good if this, max_j ||b_j - A x_j|| / ||b_j|| (the
  /// decks' residual scaling, Norm of RHS; another scaling: -1, Belos's verdict stands), meets
  /// the tolerance. One product, on that path only.
  double trueResidual(const mv_t& x, const mv_t& b) const {
    if (belos->get<std::string>("Explicit Residual Scaling", "") != "Norm of RHS") return -1.0;
    mv_t r(b, Teuchos::Copy);
    A->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);  // r = b - A x
    std::vector<double> rn(b.getNumVectors()), bn(b.getNumVectors());
    r.norm2(rn);
    b.norm2(bn);
    double worst = 0.0;
    for (std::size_t j = 0; j < rn.size(); ++j) {
      const double q = bn[j] > 0.0 ? rn[j] / bn[j] : rn[j];
      worst = std::isfinite(q) ? (q > worst ? q : worst) : std::numeric_limits<double>::infinity();  // NaN counts as infinite
    }
    return worst;
  }
};
}  // namespace Isph::Trilinos
