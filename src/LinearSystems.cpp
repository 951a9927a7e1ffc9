// SPDX-License-Identifier: BSD-3-Clause
#include "LinearSystems.hpp"
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosSolverFactory_Tpetra.hpp>
#include <BelosTpetraAdapter.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <MueLu_Hierarchy.hpp>
#include <MueLu_Level.hpp>
#include <MueLu_TpetraOperator.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <sstream>
#include <kernels/FilteredRows.hpp>
#include <stdexcept>

namespace Isph {

namespace {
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
void copyIn(const ColumnsView& from, mv_t& to) {
  auto v = to.getLocalViewDevice(Tpetra::Access::OverwriteAll);
  const int n = static_cast<int>(from.extent(0)), m = static_cast<int>(from.extent(1));
  Kokkos::parallel_for(
      "Isph::LinearSystems::copyIn", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < m; ++c) v(i, c) = from(i, c);
      });
}
void copyOut(const mv_t& from, const ColumnsView& to) {
  auto v = from.getLocalViewDevice(Tpetra::Access::ReadOnly);
  const int n = static_cast<int>(to.extent(0)), m = static_cast<int>(to.extent(1));
  Kokkos::parallel_for(
      "Isph::LinearSystems::copyOut", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < m; ++c) to(i, c) = v(i, c);
      });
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
  bool new_maps = true;  ///< a rebuild since the last solve: a new hierarchy
  double scale = 1.0;    ///< A holds the system divided by this: the right-hand side is too, apply() multiplies

  System(const std::string& n, const Teuchos::ParameterList& p)
      : name(n), settings(systemSettings(n, p)), belos(Teuchos::rcp(new Teuchos::ParameterList(settings.belos))),
        muelu(Teuchos::rcp(new Teuchos::ParameterList(settings.muelu))) {}

  /// A kept hierarchy holds the matrix it was built on (maybe this step's): the next one needs
  /// its own storage.
  bool holdsMatrix() const { return settings.reuse == PreconditionerReuse::Keep; }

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
      std::string what = e.what();
      const auto last = what.find_last_of('\n', what.find_last_not_of("\n "));
      s.message = what.substr(last == std::string::npos ? 0 : last + 1, 300);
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
      M = MueLu::CreateTpetraPreconditioner(Teuchos::rcp_implicit_cast<op_t>(B), ml);
      problem = Teuchos::null;
    } else if (settings.reuse == PreconditionerReuse::Refresh) {  // the values change every step, the pattern too if particles move
      MueLu::ReuseTpetraPreconditioner(B, *M);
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
    s.converged = ret == Belos::Converged;
    copyOut(*x, guess);
    Kokkos::fence();
    s.solve_seconds = MPI_Wtime() - t;
    return s;
  }
};
}  // namespace

struct LinearSystems::Impl {
  MPI_Comm comm;
  Teuchos::RCP<const Teuchos::Comm<int>> tcomm;
  Teuchos::RCP<const map_t> row_map, col_map;
  Teuchos::RCP<const import_t> importer;
  Teuchos::RCP<const graph_t> graph;
  Teuchos::RCP<mv_t> coordinates;
  MatrixPattern pattern;
  /// Both matrices' values when the systems are used in turn (see the constructor); not under
  /// reuse: keep, where each matrix gets storage of its own.
  matrix_t::local_matrix_device_type::values_type shared_values;
  /// Rows in place (rowsInPlace()): what the shared values hold now, and each row's diagonal of
  /// -L, kept when the first fill negates the rows (the other fill puts it back exactly).
  enum class Held { Other, Laplacian, Helmholtz, Poisson } held = Held::Other;
  Kokkos::View<double*, MemSpace> minus_l_diagonal;
  System helmholtz, poisson;
  bool with_helmholtz, in_turn;
  Impl(MPI_Comm c, const Teuchos::ParameterList& h, const Teuchos::ParameterList& p, bool with_h, bool turn)
      : comm(c), tcomm(Teuchos::rcp(new Teuchos::MpiComm<int>(c))), helmholtz("helmholtz", h), poisson("poisson", p), with_helmholtz(with_h), in_turn(turn) {}
};

LinearSystems::LinearSystems(MPI_Comm comm, const Teuchos::ParameterList& helmholtz, const Teuchos::ParameterList& poisson, bool with_helmholtz, bool in_turn)
    : impl_(std::make_unique<Impl>(comm, helmholtz, poisson, with_helmholtz, in_turn)) {}
LinearSystems::~LinearSystems() = default;

void LinearSystems::release() {
  Impl& I = *impl_;
  for (System* s : {&I.helmholtz, &I.poisson}) {
    s->new_maps = true;
    s->b = s->x = Teuchos::null;
    s->solver = Teuchos::null;
    s->problem = Teuchos::null;
    s->M = Teuchos::null;
    s->A = s->A_prec = Teuchos::null;
  }
  I.graph = Teuchos::null;
  I.shared_values = decltype(I.shared_values)();
  I.held = Impl::Held::Other;
  I.pattern = MatrixPattern();
}

void LinearSystems::setColumns(const MatrixColumns& columns, const ColumnsView& coordinates, const NullSpaceTreatment& null_space) {
  release();
  Impl& I = *impl_;
  null_space_ = null_space;
  const auto INV = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  const int n = columns.n_rows;
  Kokkos::View<const GO*, map_t::device_type> owned(columns.column_gids.data(), n);
  Kokkos::View<const GO*, map_t::device_type> cols(columns.column_gids.data(), n + columns.n_remote);
  I.row_map = Teuchos::rcp(new map_t(INV, owned, 0, I.tcomm));
  I.col_map = Teuchos::rcp(new map_t(INV, cols, 0, I.tcomm));
  // the halo knows every ghost's owner: the Import needs no directory lookup
  auto owners = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), columns.remote_owner);
  Teuchos::Array<int> remote_pids(owners.data(), owners.data() + columns.n_remote);
  I.importer = Teuchos::rcp(new import_t(I.row_map, I.col_map, remote_pids));
  I.coordinates = Teuchos::rcp(new mv_t(I.row_map, coordinates.extent(1), false));
  copyIn(coordinates, *I.coordinates);
}

void LinearSystems::setPattern(const MatrixPattern& pattern) {
  Impl& I = *impl_;
  I.pattern = pattern;
  graph_t::local_graph_device_type local(pattern.entries, pattern.row_map);
  I.graph = Teuchos::rcp(new graph_t(local, I.row_map, I.col_map, I.row_map, I.row_map, I.importer, Teuchos::null));
  using values_t = matrix_t::local_matrix_device_type::values_type;
  const size_t nnz = pattern.entries.extent(0);
  const bool shared = I.in_turn && !holdsPattern();
  if (shared && I.shared_values.extent(0) < nnz)
    I.shared_values = values_t(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::LinearSystems::values"), nnz + nnz / 16);
  I.held = Impl::Held::Other;
  if (static_cast<int>(I.minus_l_diagonal.extent(0)) != pattern.n_rows)
    I.minus_l_diagonal = Kokkos::View<double*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::LinearSystems::diagonal"), pattern.n_rows);
  for (System* s : {&I.helmholtz, &I.poisson}) {
    if (s == &I.helmholtz && !I.with_helmholtz) continue;  // explicit viscous term: no Helmholtz matrix
    s->setMatrix(I.graph, shared ? values_t(Kokkos::subview(I.shared_values, Kokkos::make_pair(size_t(0), nnz)))
                                 : values_t(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::LinearSystems::values"), nnz));
  }
}

bool LinearSystems::holdsPattern() const {
  return impl_->helmholtz.holdsMatrix() || impl_->poisson.holdsMatrix();
}

namespace {
/// values(k) = scale * rows(k); then the diagonal gets + shift + relative_shift |diagonal|;
/// the pinned row becomes identity.
void fillValues(matrix_t& A, const MatrixPattern& p, const Kokkos::View<const double*, MemSpace>& rows, double scale, double shift, double relative_shift,
                int pin) {
  A.resumeFill();
  {
    auto local = A.getLocalMatrixDevice();
    const auto values = local.values;
    const auto diag = p.diag;
    const auto row_map = p.row_map;
    Kokkos::parallel_for(
        "Isph::LinearSystems::fill", Kokkos::RangePolicy<ExecSpace>(0, p.n_rows), KOKKOS_LAMBDA(int i) {
          for (size_t k = row_map(i); k < row_map(i + 1); ++k) values(k) = i == pin ? 0.0 : scale * rows(k);
          const double a = values(diag(i));
          values(diag(i)) += i == pin ? 1.0 : shift + relative_shift * (a < 0 ? -a : a);
        });
    Kokkos::fence();
  }
  auto params = Teuchos::parameterList();
  params->set("No Nonlocal Changes", true);
  A.fillComplete(params);
}
}  // namespace

Kokkos::View<double*, MemSpace> LinearSystems::rowsInPlace() {
  Impl& I = *impl_;
  if (!I.in_turn || holdsPattern() || I.graph.is_null()) return {};
  I.held = Impl::Held::Laplacian;
  return Kokkos::subview(I.shared_values, Kokkos::make_pair(size_t(0), I.pattern.entries.extent(0)));
}

namespace {
/// In place on the shared values: the Laplacian's rows negated (first fill after they were
/// written; each row's diagonal of -L kept), then the diagonal = kept + add + relative_shift
/// |kept|; the pinned row becomes identity.
void fillInPlace(matrix_t& A, const MatrixPattern& p, const Kokkos::View<double*, MemSpace>& kept, bool negate, double add, double relative_shift, int pin) {
  A.resumeFill();
  {
    const auto values = A.getLocalMatrixDevice().values;
    const auto diag = p.diag;
    const auto row_map = p.row_map;
    Kokkos::parallel_for(
        "Isph::LinearSystems::fillInPlace", Kokkos::RangePolicy<ExecSpace>(0, p.n_rows), KOKKOS_LAMBDA(int i) {
          if (negate) {
            for (size_t k = row_map(i); k < row_map(i + 1); ++k) values(k) = -values(k);
            kept(i) = values(diag(i));
          }
          if (i == pin)
            for (size_t k = row_map(i); k < row_map(i + 1); ++k) values(k) = 0.0;
          const double a = kept(i);
          values(diag(i)) = i == pin ? 1.0 : a + add + relative_shift * (a < 0 ? -a : a);
        });
    Kokkos::fence();
  }
  auto params = Teuchos::parameterList();
  params->set("No Nonlocal Changes", true);
  A.fillComplete(params);
}
}  // namespace

namespace {
/// s.A_prec: s.A without the entries weaker than settings.filter times their row's strongest
/// off-diagonal, lumped (kernels/
/// FilteredRows.hpp), on the same maps, in storage kept from step to step.
void filterForPreconditioner(System& s, const MatrixPattern& p) {
  if (!(s.settings.filter > 0.0)) return;
  const auto lA = s.A->getLocalMatrixDevice();
  const int n = p.n_rows;
  if (static_cast<int>(s.filtered_offset.extent(0)) != n + 1)
    s.filtered_offset = Kokkos::View<size_t*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::LinearSystems::filteredOffset"), n + 1);
  const size_t nnz = filteredCount(ExecSpace(), n, lA.graph.row_map, lA.values, p.diag, s.settings.filter, s.filtered_offset);
  if (s.filtered_column.extent(0) < nnz || s.holdsMatrix()) {  // a kept preconditioner holds the last one
    s.filtered_column = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::LinearSystems::filteredColumn"), nnz + nnz / 16);
    s.filtered_value = Kokkos::View<double*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::LinearSystems::filteredValue"), nnz + nnz / 16);
  }
  const auto cols = Kokkos::subview(s.filtered_column, Kokkos::make_pair(size_t(0), nnz));
  const auto vals = Kokkos::subview(s.filtered_value, Kokkos::make_pair(size_t(0), nnz));
  filteredFill(ExecSpace(), n, lA.graph.row_map, lA.graph.entries, lA.values, p.diag, s.settings.filter, s.filtered_offset, cols, vals);
  Kokkos::fence();
  graph_t::local_graph_device_type local(cols, s.filtered_offset);
  const auto& G = *s.A->getCrsGraph();
  auto graph = Teuchos::rcp(new graph_t(local, G.getRowMap(), G.getColMap(), G.getDomainMap(), G.getRangeMap(), G.getImporter(), Teuchos::null));
  s.A_prec = Teuchos::rcp(new matrix_t(graph, matrix_t::local_matrix_device_type::values_type(vals)));
  s.A_prec->fillComplete();
}
}  // namespace

void LinearSystems::fillHelmholtz(const Kokkos::View<const double*, MemSpace>& rows, double c) {
  Impl& I = *impl_;
  if (I.held == Impl::Held::Other || rows.data() != I.shared_values.data()) {
    I.helmholtz.scale = 1.0;
    return fillValues(*I.helmholtz.A, I.pattern, rows, -c, 1.0, 0.0, -1);
  }
  // in place: the matrix holds A_H / c = I / c - L (same solution, the right-hand side / c)
  if (I.held == Impl::Held::Poisson || !(c > 0.0))
    throw std::logic_error("LinearSystems: Helmholtz rows in place need c > 0 and the Laplacian's rows or Poisson's not yet filled");
  fillInPlace(*I.helmholtz.A, I.pattern, I.minus_l_diagonal, I.held == Impl::Held::Laplacian, 1.0 / c, 0.0, -1);
  I.helmholtz.scale = c;
  I.held = Impl::Held::Helmholtz;
}
void LinearSystems::fillPoisson(const Kokkos::View<const double*, MemSpace>& rows) {
  Impl& I = *impl_;
  const auto& ns = null_space_;
  using K = NullSpaceTreatment::Kind;
  const double shift = ns.kind == K::Shift ? ns.shift : 0.0;
  const int pin = ns.kind == K::Pin ? ns.pin_row : -1;
  if (I.held == Impl::Held::Other || rows.data() != I.shared_values.data()) {
    fillValues(*I.poisson.A, I.pattern, rows, -1.0, 0.0, shift, pin);
  } else {
    if (I.held == Impl::Held::Poisson) throw std::logic_error("LinearSystems: Poisson rows in place filled twice");
    fillInPlace(*I.poisson.A, I.pattern, I.minus_l_diagonal, I.held == Impl::Held::Laplacian, 0.0, shift, pin);
    I.held = Impl::Held::Poisson;
  }
  filterForPreconditioner(I.poisson, I.pattern);
}

void LinearSystems::applyHelmholtz(const ColumnsView& x, const ColumnsView& y) {
  System& s = impl_->helmholtz;
  const int m = static_cast<int>(x.extent(1));
  if (s.b.is_null() || static_cast<int>(s.b->getNumVectors()) != m) {
    s.b = Teuchos::rcp(new mv_t(s.A->getRowMap(), m, false));
    s.x = Teuchos::rcp(new mv_t(s.A->getRowMap(), m, false));
    s.problem = Teuchos::null;
  }
  copyIn(x, *s.x);
  s.A->apply(*s.x, *s.b, Teuchos::NO_TRANS, s.scale, 0.0);
  copyOut(*s.b, y);
}

SolveStats LinearSystems::solveHelmholtz(const ColumnsView& b, const ColumnsView& x) {
  return impl_->helmholtz.solve(b, x, impl_->coordinates);
}

SolveStats LinearSystems::solvePoisson(const ColumnsView& b, const ColumnsView& x) {
  if (null_space_.kind == NullSpaceTreatment::Kind::Pin && null_space_.pin_row >= 0) {  // the pinned row's equation is delta p = 0
    const int pin = null_space_.pin_row;
    Kokkos::parallel_for(
        "Isph::LinearSystems::pin", Kokkos::RangePolicy<ExecSpace>(0, 1), KOKKOS_LAMBDA(int) {
          for (size_t c = 0; c < b.extent(1); ++c) b(pin, c) = 0.0;
        });
  }
  return impl_->poisson.solve(b, x, impl_->coordinates);
}

namespace {
std::vector<std::pair<double, double>> levels(const Teuchos::RCP<prec_t>& M) {
  std::vector<std::pair<double, double>> out;
  if (M.is_null()) return out;
  const auto H = M->GetHierarchy();
  for (int l = 0; l < H->GetNumLevels(); ++l) {
    const auto level = H->GetLevel(l);
    if (!level->IsAvailable("A")) continue;
    const auto A = level->Get<Teuchos::RCP<Xpetra::Matrix<SC, LO, GO, NO>>>("A");
    out.emplace_back(static_cast<double>(A->getGlobalNumRows()), static_cast<double>(A->getGlobalNumEntries()));
  }
  return out;
}
}  // namespace

std::vector<std::pair<double, double>> LinearSystems::helmholtzLevels() const {
  return levels(impl_->helmholtz.M);
}
std::vector<std::pair<double, double>> LinearSystems::poissonLevels() const {
  return levels(impl_->poisson.M);
}

}  // namespace Isph
