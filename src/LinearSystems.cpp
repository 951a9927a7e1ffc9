// SPDX-License-Identifier: BSD-3-Clause
#include "LinearSystems.hpp"
#include "TrilinosSystem.hpp"
#include <Teuchos_DefaultMpiComm.hpp>
#include <kernels/FilteredRows.hpp>
#include <stdexcept>

namespace Isph {

using namespace Trilinos;

struct LinearSystems::Impl {
  MPI_Comm comm;
  Teuchos::RCP<const Teuchos::Comm<int>> tcomm;
  Maps maps;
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
  for (System* s : {&I.helmholtz, &I.poisson}) s->release();
  I.graph = Teuchos::null;
  I.shared_values = decltype(I.shared_values)();
  I.held = Impl::Held::Other;
  I.pattern = MatrixPattern();
}

void LinearSystems::setColumns(const MatrixColumns& columns, const ColumnsView& coordinates, const NullSpaceTreatment& null_space) {
  release();
  Impl& I = *impl_;
  null_space_ = null_space;
  I.maps = makeMaps(columns, I.tcomm);
  I.coordinates = Teuchos::rcp(new mv_t(I.maps.row, coordinates.extent(1), false));
  copyIn(coordinates, *I.coordinates);
}

void LinearSystems::setPattern(const MatrixPattern& pattern) {
  Impl& I = *impl_;
  I.pattern = pattern;
  I.graph = makeGraph(pattern, I.maps);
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
  if (!(s.settings.filter > 0.0) || !s.markNewMatrix()) return;  // between refreshes M keeps the A_prec it was built on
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
    // a level repartitioned onto fewer ranks holds an Operator, null on the ranks left out
    const auto A = Teuchos::rcp_dynamic_cast<Xpetra::Matrix<SC, LO, GO, NO>>(level->Get<Teuchos::RCP<Xpetra::Operator<SC, LO, GO, NO>>>("A"));
    if (A.is_null()) continue;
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
