// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Reference pieces against published tables (references/): the lid-driven cavity's
/// centreline velocity against Ghia et al., and a cylinder array's drag against Sangani &
/// Acrivos. Neither has an exact field, so the velocity errors are NaN.
#include "../FlowCase.hpp"
#include <kernels/WendlandC2.hpp>
#include <references/Ghia.hpp>
#include <references/SanganiAcrivos.hpp>
#include <cmath>

namespace Isph {

/// u on the vertical centreline x = L/2 at Ghia's 15 points, by a corrected-kernel (Shepard)
/// average of the fluid particles, against their table at this Reynolds number.
class GhiaReference : public CaseReference<2> {
public:
  GhiaReference(double side, double lid_speed, double dx, double reynolds)
      : side_(side), speed_(lid_speed), dx_(dx), reynolds_(static_cast<int>(std::lround(reynolds))) {}
  std::string describe() const override { return "Ghia, Ghia & Shin (1982): u on the vertical centreline (error.ghia)"; }
  void report(YamlNode& e, MPI_Comm comm, const Particles<2>& P, double) const override {
    YamlNode& g = e["ghia"];
    const Ghia::Table* table = Ghia::table(reynolds_);
    if (!table) {
      g["note"] = "no Ghia et al. table for this Reynolds number (100, 400, 1000)";
      return;
    }
    double px[Ghia::points], py[Ghia::points], u[Ghia::points];
    for (int k = 0; k < Ghia::points; ++k) {
      px[k] = 0.5 * side_;
      py[k] = table->y[k] * side_;
    }
    probeComponent(comm, P, WendlandC2<2>(1.5 * dx_), px, py, Ghia::points, 0, u);
    double worst = 0.0;
    for (int k = 0; k < Ghia::points; ++k) {
      const double uk = u[k] / speed_;
      YamlNode& pt = g["points"][std::to_string(k)];
      pt["y"] = table->y[k];
      pt["u"] = uk;
      pt["u_ghia"] = table->u[k];
      worst = std::max(worst, std::abs(uk - table->u[k]));
    }
    g["reynolds"] = table->reynolds;
    g["max_abs_deviation"] = worst;
    g["definition"] = "max over Ghia's 15 interior points on x = 0.5 of |u/U - u_Ghia|, u from a kernel-weighted (Shepard) average of the fluid particles";
  }

private:
  double side_, speed_, dx_;
  int reynolds_;
};

/// F/(mu U) = g L^2 / (nu U) of a periodic cell of side L holding one cylinder at solid fraction
/// c, U the superficial velocity, against Sangani & Acrivos' Table 1.
class DragReference : public CaseReference<2> {
public:
  DragReference(double side, double solid_fraction, double body_force, double viscosity) : side_(side), c_(solid_fraction), g_(body_force), nu_(viscosity) {}
  std::string describe() const override { return "Sangani & Acrivos (1982) Table 1: drag F/(mu U) of a square array (error.drag)"; }
  void report(YamlNode& e, MPI_Comm comm, const Particles<2>& P, double) const override {
    const auto [flux, volume] = fluidFlux(comm, P, 0);
    // superficial velocity: the fluid's mean velocity times the porosity 1 - c (the particles'
    // volumes sum to the fluid area only up to the lattice's staircase of the cylinder)
    const double area = side_ * side_, U = flux / volume * (1.0 - c_);
    const double drag = g_ * area / (nu_ * U);
    YamlNode& d = e["drag"];
    d["solid_fraction"] = c_;
    d["superficial_velocity"] = U;
    d["particle_fluid_area_over_exact"] = volume / (area * (1.0 - c_));
    d["F_over_mu_U"] = drag;
    const double ref = SanganiAcrivos::dragAt(c_);
    d["sangani_acrivos"] = ref;
    d["relative_error"] = std::isnan(ref) ? ref : (drag - ref) / ref;
    d["definition"] =
        "F/(mu U) = g L^2 / (nu U), U = sum over fluid of V u_x / L^2 (superficial); Sangani & Acrivos Table 1 at c = 0.05, 0.1, 0.2, 0.3, 0.4, 0.5";
  }

private:
  double side_, c_, g_, nu_;
};

}  // namespace Isph
