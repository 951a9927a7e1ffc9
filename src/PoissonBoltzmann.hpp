// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The electric double layer's potential by Newton's method on the Poisson-Boltzmann
/// equation (kernels/PoissonBoltzmann.hpp): the corrected Laplacian's rows with the walls folded
/// in once per geometry, then per Newton step the Jacobian refilled in place on the same
/// pattern, one Belos/MueLu solve (ScalarSystem) and the update, until the largest update is
/// below the tolerance. A run that does not get there is a failure, with the history.
#include "Discretization.hpp"
#include "Electrokinetics.hpp"
#include "ScalarSystem.hpp"
#include <kernels/FieldCopy.hpp>
#include <kernels/PoissonBoltzmann.hpp>
#include <kernels/ScalarWallRows.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace Isph {

struct NewtonStats {
  int iterations = 0, linear_iterations = 0;
  bool converged = false;
  std::vector<double> residuals;  ///< ||F||_2 at each iterate (the last: after the final update)
  std::vector<double> updates;    ///< max |delta psi| of each step
  double seconds = 0.0;
  std::string failure;  ///< why it stopped short ("" if converged)
};

template <int Dim, class Kernel> class PoissonBoltzmann {
public:
  PoissonBoltzmann(MPI_Comm comm, const PbSettings& s, const Teuchos::ParameterList& solver) : comm_(comm), s_(s), system_(comm, "potential", solver) {
    model_.kappa2 = 1.0 / (s.debye_length * s.debye_length);
    model_.linear = s.linear;
  }

  const PbModel& model() const { return model_; }

  /// After a neighbour rebuild: the columns, and the coordinates for the multigrid.
  void setColumns(const MatrixColumns& columns, const Particles<Dim>& P) {
    ColumnsView coords("Isph::PoissonBoltzmann::coordinates", P.n_owned, Dim);
    copyRows<Dim>(ExecSpace(), P.n_owned, P.x, coords);
    system_.setColumns(columns, coords);
  }
  /// After a selection of pairs: the matrix on their pattern.
  void setPattern(const MatrixPattern& p) {
    pattern_ = p;
    system_.setPattern(p);
    const size_t nnz = p.entries.extent(0);
    if (rows_.extent(0) < nnz)  // with room: the pairs' count varies from step to step
      rows_ = ScalarView<MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::PoissonBoltzmann::rows"), nnz + nnz / 16);
    if (static_cast<int>(known_.extent(0)) < p.n_rows) {
      known_ = ScalarView<MemSpace>("Isph::PoissonBoltzmann::known", p.n_rows);
      F_ = ColumnsView("Isph::PoissonBoltzmann::F", p.n_rows, 1);
      delta_ = ColumnsView("Isph::PoissonBoltzmann::delta", p.n_rows, 1);
    }
  }

  /// psi (owned and ghosts; its fluid rows the initial guess) for the current geometry (after
  /// disc.refresh()); `wall` the walls' values (potential, or normal derivative into the fluid).
  /// On return the fluid rows hold the solution, the boundary rows `wall` (Dirichlet), the ghosts are current.
  NewtonStats solve(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, const ScalarView<MemSpace>& wall, const ScalarView<MemSpace>& psi) {
    const double t0 = MPI_Wtime();
    const ExecSpace space;
    const int nf = disc.numFluid();
    disc.laplacianRows(P, rows_);
    foldScalarWalls(space, disc.neighborhood(), nf, disc.mirror(), s_.walls, Kokkos::View<const int*, MemSpace>(P.kind), ConstScalarView<MemSpace>(P.depth),
                    ConstPointView<Dim, MemSpace>(P.normal), ConstScalarView<MemSpace>(wall), rows_, known_);
    if (s_.walls == ScalarWall::Dirichlet) copyBoundaryValues(P, wall, psi);
    NewtonStats st;
    for (int it = 0;; ++it) {
      disc.halo().update(psi);
      st.residuals.push_back(residualNorm(disc, psi));
      if (it > 0 && st.updates.back() <= s_.newton_tolerance) {
        st.converged = true;
        break;
      }
      if (it == s_.newton_max_iterations || !std::isfinite(st.residuals.back())) {
        char msg[200];
        std::snprintf(msg, sizeof msg, "Newton did not converge in %d iterations (electrokinetics.newton.max_iterations): last update %.3g, tolerance %.3g", it,
                      st.updates.empty() ? std::nan("") : st.updates.back(), s_.newton_tolerance);
        st.failure = msg;
        break;
      }
      system_.filled();
      zeroColumn(delta_);
      const SolveStats ls = system_.solve(F_, delta_);
      st.linear_iterations += ls.iterations;
      if (!ls.converged) {
        st.failure = "Newton step " + std::to_string(it + 1) + ": the linear solve (solver.potential) did not converge" +
                     (ls.message.empty() ? std::string() : ": " + ls.message);
        break;
      }
      double largest = pbUpdate(space, nf, delta_, psi);
      MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, comm_);
      st.updates.push_back(largest);
      st.iterations = it + 1;
    }
    st.seconds = MPI_Wtime() - t0;
    return st;
  }

private:
  /// ||F||_2 over all ranks at psi, the Jacobian written into the matrix as a side effect.
  double residualNorm(const Discretization<Dim, Kernel>& disc, const ScalarView<MemSpace>& psi) {
    const auto values = system_.values();
    double s = pbNewtonSystem(ExecSpace(), disc.neighborhood(), disc.numFluid(), model_, Kokkos::View<const size_t*, MemSpace>(pattern_.diag),
                              ConstScalarView<MemSpace>(rows_), ConstScalarView<MemSpace>(known_), ConstScalarView<MemSpace>(psi), values, F_);
    MPI_Allreduce(MPI_IN_PLACE, &s, 1, MPI_DOUBLE, MPI_SUM, comm_);
    return std::sqrt(s);
  }
  /// x = 0 (a kernel: no deep copy in the step).
  static void zeroColumn(const ColumnsView& x) {
    Kokkos::parallel_for(
        "Isph::PoissonBoltzmann::zero", Kokkos::RangePolicy<ExecSpace>(0, x.extent(0)), KOKKOS_LAMBDA(int i) { x(i, 0) = 0.0; });
  }
  /// The boundary particles' psi: their wall values (what the mirror meets; for output).
  static void copyBoundaryValues(const Particles<Dim>& P, const ScalarView<MemSpace>& wall, const ScalarView<MemSpace>& psi) {
    const auto kind = P.kind;
    Kokkos::parallel_for(
        "Isph::PoissonBoltzmann::boundaryValues", Kokkos::RangePolicy<ExecSpace>(0, P.size()), KOKKOS_LAMBDA(int j) {
          if (kind(j) != 0) psi(j) = wall(j);
        });
  }

  MPI_Comm comm_;
  PbSettings s_;
  PbModel model_;
  ScalarSystem system_;
  MatrixPattern pattern_;
  ScalarView<MemSpace> rows_, known_;
  ColumnsView F_, delta_;
};

}  // namespace Isph
