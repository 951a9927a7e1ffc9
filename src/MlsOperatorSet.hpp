// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The MLS operators as the discretization's alternative to the corrected SPH ones
/// (discretization.operators: mls): the fit of order 2, 3 or 4 (a run's order is chosen once)
/// refreshed with the geometry, and the operators the step applies, with the same signatures
/// as Discretization's. With walls, the velocity gradient sees a wall neighbour through the mirror
/// (MirroredWalls, as the corrected operators do); the matrix rows' wall pairs are folded by the
/// discretization (kernels/WallRows.hpp), whatever operator filled them.
#include "Particles.hpp"
#include <kernels/MlsConvectionRows.hpp>
#include <kernels/MlsDivergence.hpp>
#include <kernels/MlsGradient.hpp>
#include <kernels/MlsLaplacian.hpp>
#include <kernels/MlsVelocityGradient.hpp>
#include <stdexcept>
#include <string>

namespace Isph {

template <int Dim, class Kernel> class MlsOperatorSet {
public:
  explicit MlsOperatorSet(int order) : order_(order) {
    if (order < 2 || order > 4) throw std::invalid_argument("discretization.order must be 2, 3 or 4 for mls operators");
  }
  int order() const { return order_; }
  /// Monomials of this order's basis: a row needs at least this many neighbours.
  int basisSize() const {
    int q = 0;
    visit([&](const auto& ops) { q = std::decay_t<decltype(ops)>::Q; });
    return q;
  }

  /// Room for n rows' fits (at a rebuild; kept while it suffices), support radius eps.
  void reserve(int n, double eps) {
    visit([&](auto& ops) {
      using Ops = std::decay_t<decltype(ops)>;
      if (static_cast<int>(ops.z.extent(0)) < n) ops = Ops(n, eps);
    });
  }

  /// Fits every row of nb at its current positions; "" or what failed (the first singular row:
  /// its global id, neighbours and the basis size).
  std::string refresh(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const Particles<Dim>& P) {
    reserve(nb.n_rows, w.radius());  // allocates only if a rebuild did not
    MlsFitFailure f;
    visit([&](const auto& ops) { f = computeMlsFit(ExecSpace(), nb, w, ops); });
    if (!f) return "";
    auto gid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P.gid, Kokkos::make_pair(f.row, f.row + 1)));
    return "the MLS fit of order " + std::to_string(order_) + " is singular at " + std::to_string(f.rows) + " particle(s), the first particle " +
           std::to_string(gid(0)) + " with " + std::to_string(f.neighbors) + " neighbours for " + std::to_string(basisSize()) +
           " monomials: raise kernel.h_over_dx (a larger support) or lower discretization.order";
  }

  void gradient(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const ScalarView<MemSpace>& f, const PointView<Dim, MemSpace>& out) const {
    visit([&](const auto& ops) { mlsGradient(ExecSpace(), nb, w, ops, ConstScalarView<MemSpace>(f), out); });
  }
  void divergence(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const PointView<Dim, MemSpace>& u, const ScalarView<MemSpace>& out) const {
    visit([&](const auto& ops) { mlsDivergence(ExecSpace(), nb, w, ops, ConstPointView<Dim, MemSpace>(u), out); });
  }
  void laplacian(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const ScalarView<MemSpace>& f, const ScalarView<MemSpace>& out) const {
    visit([&](const auto& ops) { mlsLaplacian(ExecSpace(), nb, w, ops, ConstScalarView<MemSpace>(f), out); });
  }
  /// walls: null in periodic scenes.
  void velocityGradient(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const MirroredWalls<Dim, MemSpace>* walls, const PointView<Dim, MemSpace>& u,
                        const TensorView<Dim, MemSpace>& out) const {
    visit([&](const auto& ops) {
      if (walls) return mlsVelocityGradient(ExecSpace(), nb, w, ops, ConstPointView<Dim, MemSpace>(u), out, *walls);
      mlsVelocityGradient(ExecSpace(), nb, w, ops, ConstPointView<Dim, MemSpace>(u), out);
    });
  }
  void gradientAndDivergence(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const MirroredWalls<Dim, MemSpace>* walls,
                             const PointView<Dim, MemSpace>& u, const TensorView<Dim, MemSpace>& gu, const PointView<Dim, MemSpace>& v,
                             const ScalarView<MemSpace>& div) const {
    visit([&](const auto& ops) {
      const ConstPointView<Dim, MemSpace> cu(u), cv(v);
      if (walls) return mlsGradientAndDivergence(ExecSpace(), nb, w, ops, cu, gu, cv, div, *walls);
      mlsGradientAndDivergence(ExecSpace(), nb, w, ops, cu, gu, cv, div);
    });
  }
  void laplacianRows(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const ScalarView<MemSpace>& coeff) const {
    visit([&](const auto& ops) { mlsLaplacianCoefficients(ExecSpace(), nb, w, ops, coeff); });
  }
  void addConvection(const Neighborhood<Dim, MemSpace>& nb, const Kernel& w, const PointView<Dim, MemSpace>& a, double scale,
                     const ScalarView<MemSpace>& rows) const {
    visit([&](const auto& ops) { addMlsConvectionRows(ExecSpace(), nb, w, ops, ConstPointView<Dim, MemSpace>(a), scale, rows); });
  }

private:
  /// f(the fit of the run's order), const or not as the caller.
  template <class Self, class F> static void visitOrder(Self& self, const F& f) {
    if (self.order_ == 2)
      f(self.o2_);
    else if (self.order_ == 3)
      f(self.o3_);
    else
      f(self.o4_);
  }
  template <class F> void visit(const F& f) const { visitOrder(*this, f); }
  template <class F> void visit(const F& f) { visitOrder(*this, f); }
  int order_;
  MlsOperators<Dim, 2, MemSpace> o2_;  ///< only the run's order is ever allocated
  MlsOperators<Dim, 3, MemSpace> o3_;
  MlsOperators<Dim, 4, MemSpace> o4_;
};

}  // namespace Isph
