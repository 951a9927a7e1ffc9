// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The corrected-SPH discretization of a distributed particle set: halo and neighbour
/// list (rebuilt when particles have moved too far), volumes and correction tensors (refreshed
/// every step), and the operators on top of them.
#include "Halo.hpp"
#include <kernels/CorrectedDivergence.hpp>
#include <kernels/CorrectedGradient.hpp>
#include <kernels/CorrectedLaplacian.hpp>
#include <kernels/GradientCorrection.hpp>
#include <kernels/LaplacianCorrection.hpp>
#include <kernels/Volume.hpp>

namespace Isph {

template <int Dim, class Kernel> class Discretization {
public:
  Discretization(MPI_Comm comm, const Box<Dim>& box, const Kernel& w, double skin) : halo_(comm, box), w_(w), skin_(skin) {}

  /// New ghosts and neighbour list (collective); refresh() must follow.
  void rebuild(Particles<Dim>& P) {
    list_ = halo_.build(P, cutoff());
    nb_ = Neighborhood<Dim, MemSpace>(ConstPointView<Dim, MemSpace>(P.x), list_);
    if (static_cast<int>(G_.extent(0)) < P.n_owned) {
      G_ = TensorView<Dim, MemSpace>("Isph::Discretization::G", P.n_owned);
      L_ = TensorView<Dim, MemSpace>("Isph::Discretization::L", P.n_owned);
    }
  }
  /// Volumes (owned, then to ghosts) and correction tensors for the current positions.
  void refresh(Particles<Dim>& P) {
    const ExecSpace space;
    nb_.x = P.x;  // Particles may have reallocated
    computeVolumes(space, nb_, w_, P.volume);
    halo_.update(P.volume);
    computeGradientCorrection(space, nb_, w_, ConstScalarView<MemSpace>(P.volume), G_);
    computeLaplacianCorrection(space, nb_, w_, ConstScalarView<MemSpace>(P.volume), ConstTensorView<Dim, MemSpace>(G_), L_);
  }

  double cutoff() const { return w_.radius() + skin_; }
  /// Takes effect at the next rebuild().
  void setSkin(double skin) { skin_ = skin; }
  const Kernel& kernel() const { return w_; }
  const Halo<Dim>& halo() const { return halo_; }
  const NeighborList<MemSpace>& neighbors() const { return list_; }
  const Neighborhood<Dim, MemSpace>& neighborhood() const { return nb_; }
  ConstTensorView<Dim, MemSpace> G() const { return G_; }
  ConstTensorView<Dim, MemSpace> L() const { return L_; }

  // operators on owned rows; f must hold current ghost values (halo().update(f))
  void gradient(const Particles<Dim>& P, const ScalarView<MemSpace>& f, const PointView<Dim, MemSpace>& out) const {
    correctedGradient(ExecSpace(), nb_, w_, ConstScalarView<MemSpace>(P.volume), G(), ConstScalarView<MemSpace>(f), out);
  }
  void divergence(const Particles<Dim>& P, const PointView<Dim, MemSpace>& u, const ScalarView<MemSpace>& out) const {
    correctedDivergence(ExecSpace(), nb_, w_, ConstScalarView<MemSpace>(P.volume), G(), ConstPointView<Dim, MemSpace>(u), out);
  }
  void laplacian(const Particles<Dim>& P, const ScalarView<MemSpace>& f, const ScalarView<MemSpace>& out) const {
    correctedLaplacian(ExecSpace(), nb_, w_, ConstScalarView<MemSpace>(P.volume), G(), L(), ConstScalarView<MemSpace>(f), out);
  }
  /// Laplacian rows on the neighbour list's pattern (what the implicit solver assembles).
  void laplacianRows(const Particles<Dim>& P, const ScalarView<MemSpace>& coeff) const {
    laplacianCoefficients(ExecSpace(), nb_, w_, ConstScalarView<MemSpace>(P.volume), G(), L(), coeff);
  }

private:
  Halo<Dim> halo_;
  Kernel w_;
  double skin_;
  NeighborList<MemSpace> list_;
  Neighborhood<Dim, MemSpace> nb_;
  TensorView<Dim, MemSpace> G_, L_;
};

} // namespace Isph
