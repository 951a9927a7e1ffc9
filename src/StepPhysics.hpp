// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A physics piece of the projection step besides Navier-Stokes (electrokinetics; next,
/// surface tension): virtual at this level, its loops kernels below. The step calls it at fixed
/// points in phase order (src/ProjectionSolver.hpp): after a neighbour rebuild, after the
/// step's geometry moved (pairs, volumes, corrections and wall distances at the midpoint), and
/// in the predictor, where it adds its body force. A scene without one allocates nothing of it,
/// and its phase reads zero.
#include "Discretization.hpp"
#include "LinearSystems.hpp"
#include "Yaml.hpp"
#include <string>

namespace Isph {

template <int Dim, class Kernel> class StepPhysics {
public:
  virtual ~StepPhysics() = default;
  /// New columns after a neighbour rebuild (with more than one rank the particles may have moved between ranks).
  virtual void rebuilt(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P) = 0;
  /// The geometry moved (pattern: the pairs' matrix pattern): "" or why the piece failed.
  virtual std::string geometry(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, const MatrixPattern& pattern) = 0;
  /// rhs += dt times its body force per unit mass, on the owned fluid rows 0 ... n_fluid - 1.
  virtual void addForce(int n_fluid, double dt, double density, const ColumnsView& rhs) const = 0;
  /// Its section of the report (collective).
  virtual void report(YamlNode& node, MPI_Comm comm) const = 0;
};

}  // namespace Isph
