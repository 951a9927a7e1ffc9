// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Geometry piece: a box with fluid in [0, extent_d] along each direction, periodic or
/// walled; walled directions get wall layers one kernel support thick outside the fluid. Solids
/// (docs/METHOD.md §3) turn lattice sites into wall particles or leave them out; the deck's
/// `solids` map adds obstacles (and then the scene's reference no longer applies).
#include "../FlowCase.hpp"
#include "../SolidsDeck.hpp"
#include "NoReference.hpp"
#include <src/WalledLattice.hpp>
#include <cmath>
#include <memory>
#include <vector>

namespace Isph {

/// A plane at x_axis = at, its normal `side` (+1 or -1) into the fluid, moving tangentially at `velocity`.
inline Solid plane(int dim, int axis, double at, int side, const double (&velocity)[3] = {0, 0, 0}, double slip = -1.0) {
  Solid s;
  s.type = Solid::Plane;
  s.a[axis] = at;
  s.b[axis] = side;
  for (int d = 0; d < dim; ++d) s.velocity[d] = velocity[d];
  s.slip = slip;
  return s;
}

template <int Dim> class WalledBox : public CaseGeometry<Dim> {
public:
  /// Fluid extents, which directions are walled, the spacing dx and the report's length scale.
  WalledBox(const FlowSettings& s, double dx, const double (&extent)[Dim], const bool (&walled)[Dim], double length_scale) : dx_(dx), length_(length_scale) {
    const int layers = static_cast<int>(std::ceil(2.0 * s.h_over_dx - 1e-9));  // one kernel support
    thickness_ = layers * dx;
    for (int a = 0; a < Dim; ++a) {
      const int n = static_cast<int>(std::lround(extent[a] / dx));
      require(std::abs(n * dx - extent[a]) < 1e-9 * extent[a],
              "the domain length along direction " + std::to_string(a) + " must be a whole number of spacings (" + std::to_string(extent[a] / dx) + ")");
      box_.periodic[a] = fluid_box_.periodic[a] = !walled[a];
      fluid_box_.lo[a] = 0.0;
      fluid_box_.hi[a] = extent[a];
      const int extra = walled[a] ? layers : 0;
      box_.lo[a] = -extra * dx;
      box_.hi[a] = extent[a] + extra * dx;
      sites_[a] = n + 2 * extra;
      if (!walled[a]) requirePeriodicRoom(s.h_over_dx, s.skin, a, n);
    }
  }
  void add(const Solid& solid) { solids_.push_back(solid); }
  /// A voxel image as a solid (its Solid::Voxels entry, added here) with its distance field.
  void addVoxels(const Solid& solid, const VoxelField& field) {
    solids_.push_back(solid);
    voxels_ = field;
  }
  /// Adds the deck's extra solids (obstacles) and returns the scene's reference, or none if
  /// there were any (the scene's reference does not apply to them).
  std::unique_ptr<CaseReference<Dim>> addDeckSolids(const Teuchos::ParameterList& deck, std::unique_ptr<CaseReference<Dim>> reference) {
    const auto extra = parseSolids(deck.sublist("solids"), Dim);
    if (extra.empty()) return reference;
    solids_.insert(solids_.end(), extra.begin(), extra.end());
    return std::make_unique<NoReference<Dim>>("none: the deck adds solids", "the deck adds solids: the scene's reference does not apply");
  }

  Box<Dim> box() const override { return box_; }
  double spacing() const override { return dx_; }
  double length() const override { return length_; }
  double sites() const override {
    double n = 1.0;
    for (int a = 0; a < Dim; ++a) n *= sites_[a];
    return n;
  }
  Particles<Dim> particles(MPI_Comm comm) override {
    const Geometry<Dim> geometry(solids_, box_, thickness_, voxels_);
    Particles<Dim> P = makeWalledParticles<Dim>(comm, box_, fluid_box_, sites_, dx_, thickness_, geometry, counts_);
    require(counts_.fluid > 0, "the solids leave no fluid particle in the domain");
    return P;
  }
  void report(YamlNode& e) const override {
    e["fluid_sites"] = counts_.fluid;
    e["wall_sites"] = counts_.wall;
  }
  void save(RunState& r) const override { r.put("geometry.sites", {double(counts_.fluid), double(counts_.wall)}); }
  void restore(const RunState& r) override {
    if (!r.has("geometry.sites")) return;
    counts_.fluid = static_cast<long long>(r.get("geometry.sites").at(0));
    counts_.wall = static_cast<long long>(r.get("geometry.sites").at(1));
  }

private:
  Box<Dim> box_, fluid_box_;
  Kokkos::Array<int, Dim> sites_;
  double dx_, length_, thickness_ = 0.0;
  std::vector<Solid> solids_;
  VoxelField voxels_;
  WalledCounts counts_;
};

/// The 2D column [0, W] x [0, 2W] of the two-fluid scenes: free-slip sides (they own the
/// corners), no-slip floor and lid; the report's length scale W.
inline std::unique_ptr<WalledBox<2>> walledColumn(const FlowSettings& s, double W, double dx) {
  const double extent[2] = {W, 2.0 * W};
  const bool walled[2] = {true, true};
  auto box = std::make_unique<WalledBox<2>>(s, dx, extent, walled, W);
  for (const Solid& wall : {plane(2, 0, 0.0, 1, {0, 0, 0}, 0.0), plane(2, 0, W, -1, {0, 0, 0}, 0.0), plane(2, 1, 0.0, 1), plane(2, 1, 2.0 * W, -1)})
    box->add(wall);
  return box;
}

}  // namespace Isph
