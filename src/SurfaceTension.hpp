// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The multiphase piece's surface tension models (`multiphase.surface_tension.model`):
/// each turns the interface the piece measured (the smoothed colour's normals, the particles'
/// colours) into an acceleration at the step's geometry.
/// - csf: the continuum surface force sigma kappa (1/rho) grad c (kernels/InterfaceCurvature.hpp),
///   the contact angle imposed on the normals near walls (kernels/ContactAngle.hpp);
/// - pairwise: forces between particles of different fluids as the divergence of their stress
///   (kernels/PairwiseForce.hpp), the contact angle from the walls' pull on the second fluid
///   (Young's law) as the interface force of the walls' energy.
#include "MultiphaseSettings.hpp"
#include "StepPhysics.hpp"
#include <kernels/ContactAngle.hpp>
#include <kernels/InterfaceCurvature.hpp>
#include <kernels/PairwiseForce.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace Isph {

/// What the piece measured of the interface at the step's geometry (ghosts current unless said).
template <int Dim> struct InterfaceFields {
  PointView<Dim, MemSpace> normal;  ///< grad c~
  PointView<Dim, MemSpace> unit;    ///< its unit normals (owned rows; a model may turn them)
  ScalarView<MemSpace> colour;      ///< the particles' colour (with walls: theirs carried from the fluid)
  const Materials* materials = nullptr;
  ScalarView<MemSpace> density;
};

template <int Dim, class Kernel> class SurfaceForce {
public:
  virtual ~SurfaceForce() = default;
  virtual const char* name() const = 0;
  /// Room for the particles (capacity), and what depends on the kernel.
  virtual void rebuilt(const Discretization<Dim, Kernel>&, int /*capacity*/) {}
  /// accel of the owned fluid rows.
  virtual void accelerate(const Discretization<Dim, Kernel>&, const Particles<Dim>&, const InterfaceFields<Dim>&, const PointView<Dim, MemSpace>& accel) = 0;
  virtual std::vector<std::pair<std::string, ConstScalarView<MemSpace>>> outputFields() const { return {}; }
  virtual void report(YamlNode&) const {}
};

template <int Dim, class Kernel> class CsfForce : public SurfaceForce<Dim, Kernel> {
public:
  explicit CsfForce(const MultiphaseSettings& s) : s_(s) {}
  const char* name() const override { return "csf"; }
  void rebuilt(const Discretization<Dim, Kernel>&, int capacity) override {
    if (static_cast<int>(kappa_.extent(0)) >= capacity) return;
    kappa_ = ScalarView<MemSpace>("Isph::Multiphase::curvature", capacity);
    kappa_local_ = ScalarView<MemSpace>("Isph::Multiphase::localCurvature", capacity);
    weighted_ = PointView<Dim, MemSpace>("Isph::Multiphase::weightedColourGradient", capacity);
  }
  void accelerate(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, const InterfaceFields<Dim>& in,
                  const PointView<Dim, MemSpace>& accel) override {
    const ExecSpace space;
    const auto& nb = disc.neighborhood();
    if (s_.contact_angle > 0.0 && disc.hasWalls())
      imposeContactAngle<ExecSpace, Dim>(space, nb, disc.numFluid(), std::cos(s_.contact_angle), std::sin(s_.contact_angle),
                                         Kokkos::View<const int*, MemSpace>(P.kind), ConstPointView<Dim, MemSpace>(P.normal), in.unit);
    disc.halo().update(in.unit);
    interfaceCurvature(space, nb, disc.kernel(), ConstScalarView<MemSpace>(P.volume), disc.G(), ConstPointView<Dim, MemSpace>(in.unit), kappa_local_);
    disc.halo().update(kappa_local_);
    disc.halo().update(in.normal);
    disc.gradient(P, *in.materials, in.colour, weighted_);  // rho0 (1/rho) grad c of the particles' own colour, as the pressure's
    surfaceTensionForce(space, nb, disc.kernel(), ConstScalarView<MemSpace>(P.volume), ConstPointView<Dim, MemSpace>(in.normal),
                        ConstScalarView<MemSpace>(kappa_local_), ConstPointView<Dim, MemSpace>(weighted_), s_.sigma / s_.rho0(), kappa_, accel);
  }
  std::vector<std::pair<std::string, ConstScalarView<MemSpace>>> outputFields() const override { return {{"curvature", kappa_}}; }

private:
  MultiphaseSettings s_;
  ScalarView<MemSpace> kappa_{"Isph::Multiphase::curvature", 0}, kappa_local_;
  PointView<Dim, MemSpace> weighted_;
};

template <int Dim, class Kernel> class PairwiseSurfaceForce : public SurfaceForce<Dim, Kernel> {
public:
  explicit PairwiseSurfaceForce(const MultiphaseSettings& s) : s_(s) {}
  const char* name() const override { return "pairwise"; }
  /// The strengths from sigma and the support: sigma = lambda s, the walls' -s cos(theta).
  void rebuilt(const Discretization<Dim, Kernel>& disc, int capacity) override {
    support_ = disc.kernel().radius();
    lambda_ = pairwiseLambda(Dim, support_, std::pow(s_.spacing, Dim));
    strength_ = s_.sigma / lambda_;
    wall_strength_ = s_.contact_angle > 0.0 ? -strength_ * std::cos(s_.contact_angle) : 0.0;
    if (static_cast<int>(stress_[0].extent(0)) >= capacity) return;
    for (int a = 0; a < Dim; ++a) stress_[a] = PointView<Dim, MemSpace>("Isph::Multiphase::pairStress", capacity);
    if (s_.pairwise_smoothing > 0) smoothed_ = PointView<Dim, MemSpace>("Isph::Multiphase::pairStressSmoothed", capacity);
    if (wall_strength_ == 0.0 || !disc.hasWalls()) return;
    phi_ = ScalarView<MemSpace>("Isph::Multiphase::wallEnergy", capacity);
    weighted_ = PointView<Dim, MemSpace>("Isph::Multiphase::weightedColourGradient", capacity);
    pull_ = PointView<Dim, MemSpace>("Isph::Multiphase::wallPull", capacity);
  }
  /// The fluid pairs' stress, smoothed, its divergence; with walls that pull, the pull of their
  /// energy at the interface, smoothed as much.
  void accelerate(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, const InterfaceFields<Dim>& in,
                  const PointView<Dim, MemSpace>& accel) override {
    const auto& nb = disc.neighborhood();
    pairStress(ExecSpace(), nb, support_, strength_, Kokkos::View<const int*, MemSpace>(P.kind), ConstScalarView<MemSpace>(P.colour),
               ConstScalarView<MemSpace>(P.volume), stress_);
    for (int a = 0; a < Dim; ++a) smooth(disc, P, stress_[a]);
    stressDivergence(ExecSpace(), nb, disc.numFluid(), disc.kernel(), ConstScalarView<MemSpace>(P.volume), disc.G(), ConstScalarView<MemSpace>(in.density),
                     stress_, accel);
    if (wall_strength_ == 0.0 || !disc.hasWalls()) return;
    wallEnergy(ExecSpace(), nb, disc.numFluid(), support_, wall_strength_, Kokkos::View<const int*, MemSpace>(P.kind), ConstScalarView<MemSpace>(P.volume),
               phi_);
    disc.gradient(P, *in.materials, in.colour, weighted_);  // rho0 (1/rho) grad c, as the pressure's
    wallPull(ExecSpace(), disc.numFluid(), nb.n_rows, s_.rho0(), ConstScalarView<MemSpace>(phi_), ConstPointView<Dim, MemSpace>(weighted_), pull_);
    smooth(disc, P, pull_);
    addPull(ExecSpace(), disc.numFluid(), ConstPointView<Dim, MemSpace>(pull_), accel);
  }
  void report(YamlNode& e) const override {
    YamlNode& p = e["pairwise"];
    p["support"] = support_;
    p["lambda"] = lambda_;
    p["strength"] = strength_;
    p["wall_strength"] = wall_strength_;
  }

private:
  MultiphaseSettings s_;
  double support_ = 0.0, lambda_ = 0.0, strength_ = 0.0, wall_strength_ = 0.0;
  ScalarView<MemSpace> phi_;                                           ///< the walls' energy density (walls with a contact angle)
  PointView<Dim, MemSpace> stress_[Dim], smoothed_, weighted_, pull_;  ///< the pairs' stress, row by row; a smoothing pass's

  /// f on ghosts, then the deck's passes of the kernel's Shepard mean over the rows (f's ghosts current).
  void smooth(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, PointView<Dim, MemSpace>& f) {
    disc.halo().update(f);
    for (int k = 0; k < s_.pairwise_smoothing; ++k) {
      fluidMean(ExecSpace(), disc.neighborhood(), disc.neighborhood().n_rows, disc.kernel(), Kokkos::View<const int*, MemSpace>(P.kind),
                ConstScalarView<MemSpace>(P.volume), ConstPointView<Dim, MemSpace>(f), smoothed_);
      std::swap(f, smoothed_);
      disc.halo().update(f);
    }
  }
};

template <int Dim, class Kernel> std::unique_ptr<SurfaceForce<Dim, Kernel>> makeSurfaceForce(const MultiphaseSettings& s) {
  if (s.model == SurfaceTensionModel::Pairwise) return std::make_unique<PairwiseSurfaceForce<Dim, Kernel>>(s);
  return std::make_unique<CsfForce<Dim, Kernel>>(s);
}

}  // namespace Isph
