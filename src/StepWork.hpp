// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The projection step's work arrays, sized at a neighbour rebuild (the pair rows: when the pairs outgrow them):
/// what the step started from, the solvers' columns, gradients, and the matrix rows. Arrays a
/// mode does not use are not allocated (walls' known part, the pressure's own rows).
#include "LinearSystems.hpp"
#include "StepMode.hpp"
#include <kernels/Types.hpp>

namespace Isph {

template <int Dim> struct StepWork {
  ColumnsView un, rhs, au, ustar_cols, coords, b, dp_cols;    ///< owned rows
  PointView<Dim, MemSpace> grad, shift, x_ref, x_old, known;  ///< owned rows
  ScalarView<MemSpace> p_old, div;                            ///< owned rows
  TensorView<Dim, MemSpace> grad_u, grad_aux;                 ///< owned rows
  PointView<Dim, MemSpace> ustar;                             ///< with ghosts
  ScalarView<MemSpace> dp, comp;                              ///< with ghosts
  ScalarView<MemSpace> rows, poisson_rows;                    ///< one entry per neighbour pair

  void allocate(int n, int capacity, const StepMode& mode) {
    if (static_cast<int>(un.extent(0)) != n) {
      un = ColumnsView("Isph::Projection::un", n, Dim);
      rhs = ColumnsView("Isph::Projection::rhs", n, Dim);
      au = ColumnsView("Isph::Projection::au", n, Dim);
      ustar_cols = ColumnsView("Isph::Projection::ustarCols", n, Dim);
      coords = ColumnsView("Isph::Projection::coords", n, Dim);
      b = ColumnsView("Isph::Projection::b", n, 1);
      dp_cols = ColumnsView("Isph::Projection::dpCols", n, 1);
      grad = PointView<Dim, MemSpace>("Isph::Projection::grad", n);
      shift = PointView<Dim, MemSpace>("Isph::Projection::shift", n);
      x_ref = PointView<Dim, MemSpace>("Isph::Projection::xRef", n);
      x_old = PointView<Dim, MemSpace>("Isph::Projection::xOld", n);
      p_old = ScalarView<MemSpace>("Isph::Projection::pOld", n);
      div = ScalarView<MemSpace>("Isph::Projection::div", n);
      grad_u = TensorView<Dim, MemSpace>("Isph::Projection::gradU", n);
      if (mode.walled()) {
        known = PointView<Dim, MemSpace>("Isph::Projection::wallKnown", n);
        grad_aux = TensorView<Dim, MemSpace>("Isph::Projection::gradAux", n);
      }
    }
    if (static_cast<int>(ustar.extent(0)) < capacity) {
      ustar = PointView<Dim, MemSpace>("Isph::Projection::ustar", capacity);
      dp = ScalarView<MemSpace>("Isph::Projection::dp", capacity);
      comp = ScalarView<MemSpace>("Isph::Projection::component", capacity);
    }
  }
  /// Room for the rows of `pairs` neighbour pairs, with a sixteenth to spare (the pairs within the
  /// support change from step to step: this allocates only when they outgrow it); `own_rows`
  /// false: the Laplacian's rows live in the matrices (LinearSystems::rowsInPlace).
  void reservePairs(size_t pairs, const StepMode& mode, bool own_rows = true) {
    const size_t room = pairs + pairs / 16;
    if (!own_rows) rows = ScalarView<MemSpace>();
    if (own_rows && rows.extent(0) < pairs) rows = ScalarView<MemSpace>("Isph::Projection::laplacianRows", room);
    if (mode.separatePoissonRows() && poisson_rows.extent(0) < pairs) poisson_rows = ScalarView<MemSpace>("Isph::Projection::poissonRows", room);
  }
};

}  // namespace Isph
