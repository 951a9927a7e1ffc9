// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The kind of step the projection solver takes, fixed when it is built: boundaries
/// (periodic box, or walls), particle motion (Lagrangian, or fixed: the Eulerian form with the
/// advection term in the velocity rows) and the viscous term (implicit theta-scheme, or explicit
/// for comparison). One rule says which combinations run, for the deck check and the solver.
#include <string>

namespace Isph {

enum class Boundaries { Periodic, Walled };
enum class Motion { Lagrangian, Fixed };
enum class ViscousTerm { Implicit, Explicit };
/// How slip (Robin) walls are treated: the Robin profile through each mirrored pair, or Pan et
/// al.'s continuous boundary force.
enum class RobinWalls { Mirror, BoundaryForce };

struct StepMode {
  Boundaries boundaries = Boundaries::Periodic;
  Motion motion = Motion::Lagrangian;
  ViscousTerm viscous = ViscousTerm::Implicit;

  bool walled() const { return boundaries == Boundaries::Walled; }
  bool lagrangian() const { return motion == Motion::Lagrangian; }
  bool implicitViscous() const { return viscous == ViscousTerm::Implicit; }
  /// The velocity rows differ from the pressure's Laplacian (the walls' mirror, the advection
  /// term), so the pressure keeps rows of its own.
  bool separatePoissonRows() const { return walled() || !lagrangian(); }
};

/// Why a combination cannot run, naming the deck keys ("" if it can).
inline std::string unsupported(const StepMode& m) {
  if (m.walled() && !m.implicitViscous()) return "time.theta = 0 (explicit viscous term) is for periodic scenes; walls need theta in [0.5, 1]";
  if (!m.lagrangian() && !m.implicitViscous())
    return "particles.move = false puts the advection term in the implicit velocity rows: it needs time.theta in [0.5, 1]";
  return "";
}

}  // namespace Isph
