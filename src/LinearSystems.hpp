// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The two implicit systems of the projection step on one sparsity pattern: Helmholtz
/// (I - c L) for all velocity components at once, and the pressure-increment Poisson system -L,
/// as Tpetra matrices filled in place by Kokkos kernels, solved by Belos (GMRES by default) with
/// MueLu smoothed aggregation. Tpetra, Belos and MueLu stay behind this interface (one .cpp;
/// the settings are read in SystemSettings.cpp).
#include "Choice.hpp"
#include "MatrixPattern.hpp"
#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <memory>
#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

namespace Isph {

/// n_owned x columns, the layout Tpetra::MultiVector uses.
using ColumnsView = MultiColumnView<MemSpace>;

enum class KrylovSolver { GMRES, CG };
/// What happens to a system's preconditioner while the graph is unchanged.
enum class PreconditionerReuse { Keep, Refresh, Rebuild };
/// MueLu smoothed-aggregation multigrid, or (for diagonally dominant systems: a Helmholtz
/// predictor at time steps near the explicit viscous limit) one level of Chebyshev smoothing,
/// which needs no hierarchy.
enum class PreconditionerType { Amg, Chebyshev };

/// One system's solver settings, read and checked once (systemSettings()).
struct SystemSettings {
  KrylovSolver solver = KrylovSolver::GMRES;
  PreconditionerReuse reuse = PreconditionerReuse::Keep;
  PreconditionerType type = PreconditionerType::Amg;
  double filter = 0.0;    ///< > 0: the preconditioner is built on A without its entries weaker than filter times their row's strongest off-diagonal (lumped)
  int refresh_every = 1;  ///< reuse refresh: the solves between refreshes (> 1 only with filter > 0: the hierarchy keeps its matrix)
  Teuchos::ParameterList belos, muelu;  ///< passed to the libraries as given (Chebyshev: MueLu on one level)
};

const Choices<KrylovSolver>& krylovSolvers();
const Choices<PreconditionerType>& preconditionerTypes();
const Choices<PreconditionerReuse>& preconditionerReuses();

/// Reads `p` (solver: GMRES|CG, preconditioner.reuse: keep|refresh|rebuild, preconditioner.type:
/// amg|chebyshev (absent: amg), preconditioner.filter in [0, 1) (absent: 0), preconditioner.refresh_every >= 1, Belos, MueLu) of
/// system `name`; throws std::invalid_argument naming the key `solver.NAME....` and its options.
SystemSettings systemSettings(const std::string& name, const Teuchos::ParameterList& p);

/// p's `key` if it holds a T, else `fallback`, without writing the fallback into p (as
/// ParameterList::get with a default does, which would hand MueLu keys the deck never set).
template <class T> T parameterOr(const Teuchos::ParameterList& p, const std::string& key, const T& fallback) {
  return p.isType<T>(key) ? p.get<T>(key) : fallback;
}

/// MueLu settings that put the coarsest level onto one rank (repartitioning with a
/// subcommunicator), where KLU2 solves it exactly at any rank count; the decks' default.
void setCoarsestOnOneRank(Teuchos::ParameterList& muelu);

struct SolveStats {
  int iterations = 0;
  double achieved_tolerance = 0.0;
  bool converged = true;
  bool loss_of_accuracy = false;  ///< Belos flagged one (converged: the true residual met the tolerance anyway)
  double true_residual = -1.0;    ///< max_j |b_j - A x_j| / |b_j|, measured after a loss of accuracy only (-1: not measured)
  double setup_seconds = 0.0;     ///< preconditioner build or refresh
  enum class Setup { Applied, Refreshed, Built } setup = Setup::Applied;  ///< what the solve did to its preconditioner first
  double solve_seconds = 0.0;
  std::string message;  ///< why a solve failed, when a library said so
};

/// Iterations and seconds of a system's solves, accumulated over a run.
struct IterationCount {
  int min = 1 << 30, max = 0;
  long long sum = 0, count = 0;
  double setup_s = 0.0, solve_s = 0.0;
  long long builds = 0, refreshes = 0;  ///< of the preconditioner (the other solves applied it as it was)
  long long accepted_loss = 0;          ///< solves Belos called unconverged for a loss of accuracy whose true residual met the tolerance
  void add(const SolveStats& s) {
    accepted_loss += s.loss_of_accuracy && s.converged;
    builds += s.setup == SolveStats::Setup::Built;
    refreshes += s.setup == SolveStats::Setup::Refreshed;
    min = std::min(min, s.iterations);
    max = std::max(max, s.iterations);
    sum += s.iterations;
    ++count;
    setup_s += s.setup_seconds;
    solve_s += s.solve_seconds;
  }
  double mean() const { return count ? static_cast<double>(sum) / count : 0.0; }
  std::vector<double> values() const {
    return {double(min), double(max), double(sum), double(count), setup_s, solve_s, double(builds), double(refreshes), double(accepted_loss)};
  }
  void setValues(const std::vector<double>& v) {
    if (v.size() < 6 || v.size() > 9 || v.size() == 7) return;  // 6, 8: checkpoints from before the build and accepted-loss counts
    if (v.size() >= 8) builds = static_cast<long long>(v[6]), refreshes = static_cast<long long>(v[7]);
    if (v.size() == 9) accepted_loss = static_cast<long long>(v[8]);
    min = static_cast<int>(v[0]);
    max = static_cast<int>(v[1]);
    sum = static_cast<long long>(v[2]);
    count = static_cast<long long>(v[3]);
    setup_s = v[4];
    solve_s = v[5];
  }
};

/// How the Poisson system of a fully periodic box loses its constant null space.
struct NullSpaceTreatment {
  enum class Kind { None, Shift, Pin } kind = Kind::None;
  double shift = 1e-10;  ///< Shift: diagonal += shift |diagonal|
  int pin_row = -1;      ///< Pin: this local row becomes delta p = 0 (-1: not on this rank)
};

class LinearSystems {
public:
  /// `helmholtz` and `poisson` hold, each: solver (GMRES|CG), Belos and MueLu sublists (passed
  /// to the libraries as given) and preconditioner.reuse (refresh|keep|rebuild). Without
  /// `with_helmholtz` (an explicit viscous term) no Helmholtz matrix is built. `in_turn`: the
  /// systems are used one at a time, each filled, applied and solved before the other is filled
  /// (the projection step), so both matrices keep their values in one array (8 bytes per pair
  /// less); each preconditioner is refreshed on its own matrix before it is applied.
  LinearSystems(MPI_Comm comm, const Teuchos::ParameterList& helmholtz, const Teuchos::ParameterList& poisson, bool with_helmholtz = true,
                bool in_turn = false);
  ~LinearSystems();
  LinearSystems(const LinearSystems&) = delete;
  LinearSystems& operator=(const LinearSystems&) = delete;

  /// Lets go of the matrices and preconditioners (before a neighbour rebuild, so that the old
  /// and the new ones never coexist); setColumns() and setPattern() must follow.
  void release();
  /// New columns (after a neighbour rebuild): maps and Import (from the known ghost owners, no
  /// directory lookup); the next solves build fresh preconditioners. `null_space`: how a
  /// singular (fully periodic) Poisson system is made solvable.
  void setColumns(const MatrixColumns& columns, const ColumnsView& coordinates, const NullSpaceTreatment& null_space);
  /// A new pattern on the current columns (every step: the pairs within the support): graph and
  /// matrices, their values' storage reused; the preconditioners are kept, refreshed or rebuilt
  /// at the next solves as preconditioner.reuse says.
  void setPattern(const MatrixPattern& pattern);
  /// A preconditioner still holds a matrix on the current pattern (reuse: keep): the next
  /// pattern needs storage of its own.
  bool holdsPattern() const;

  /// The matrices' own storage for the Laplacian's rows (systems in turn, not under reuse: keep;
  /// else empty), after setPattern(): rows written there need no array of their own. The fills
  /// given this View then turn it into each matrix in place (Helmholtz first, as A_H / c with
  /// the right-hand side scaled to match; Poisson exactly -L), once each until it is rewritten.
  Kokkos::View<double*, MemSpace> rowsInPlace();
  /// A_H = I - c L, L given as corrected-Laplacian rows on the neighbour list's entries.
  void fillHelmholtz(const Kokkos::View<const double*, MemSpace>& laplacian_rows, double c);
  /// A_P = -L, with the null-space treatment (shifted diagonal, or a pinned identity row).
  void fillPoisson(const Kokkos::View<const double*, MemSpace>& laplacian_rows);

  /// y = A_H x (owned rows; ghosts are imported by Tpetra).
  void applyHelmholtz(const ColumnsView& x, const ColumnsView& y);
  /// Solves A x = b; x holds the initial guess on entry.
  SolveStats solveHelmholtz(const ColumnsView& b, const ColumnsView& x);
  SolveStats solvePoisson(const ColumnsView& b, const ColumnsView& x);

  const NullSpaceTreatment& nullSpace() const { return null_space_; }
  /// Rows and nonzeros of every level of the current multigrid hierarchies (empty before the
  /// first solve), for the bandwidth model. Collective.
  std::vector<std::pair<double, double>> helmholtzLevels() const;
  std::vector<std::pair<double, double>> poissonLevels() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  NullSpaceTreatment null_space_;
};

}  // namespace Isph
