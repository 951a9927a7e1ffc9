// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Geometry piece: a periodic cube [0, domain.length]^Dim filled with `resolution`
/// particles per side, optionally perturbed (keys domain.length, perturbation).
#include "../FlowCase.hpp"
#include <src/LatticeParticles.hpp>
#include <cmath>

namespace Isph {

/// Declares the piece's keys (domain.length, perturbation).
inline void periodicLatticeKeys(Teuchos::ParameterList& p) {
  p.sublist("domain").set("length", 2.0 * M_PI, "side of the periodic box (length units of the deck); the flow has wavenumber 2 pi / length");
  p.set("perturbation", 0.0, "random perturbation of the initial lattice, in spacings (0 to 0.5)");
}

template <int Dim> class PeriodicLattice : public CaseGeometry<Dim> {
public:
  /// Reads and checks them (s.resolution: particles per side).
  PeriodicLattice(const FlowSettings& s, const Teuchos::ParameterList& deck)
      : length_(deck.sublist("domain").get<double>("length")), perturbation_(readPerturbation(deck)), resolution_(s.resolution) {
    require(std::isfinite(length_) && length_ > 0.0, "domain.length must be > 0");
    for (int d = 0; d < Dim; ++d) requirePeriodicRoom(s.h_over_dx, s.skin, d, resolution_);
  }
  Box<Dim> box() const override { return Box<Dim>::periodicCube(0.0, length_); }
  double spacing() const override { return length_ / resolution_; }
  double length() const override { return length_; }
  double sites() const override { return std::pow(static_cast<double>(resolution_), Dim); }
  Particles<Dim> particles(MPI_Comm comm) override {
    return makeLatticeParticles<Dim>(comm, box(), uniformCounts<Dim>(resolution_), perturbation_, 1, InitialLayout::Blocks);
  }

private:
  double length_, perturbation_;
  int resolution_;
};

}  // namespace Isph
