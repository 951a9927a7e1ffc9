// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Reference piece of a packed column (flow along y through beads): what users measure, in
/// the report's error.bead_pack section, against the packed-bed correlations and the published
/// table (references/PackedBed.hpp). Cross-sections are one lattice layer of fluid particles
/// (|y - y_k| < dx/2); volumes are the lattice's dx^3 (fixed particles).
/// - porosity: fluid particles x dx^3 over the column's volume of the layers from one measuring
///   plane to the other, next to the geometry's own porosity there (the sphere list's by exact
///   sphere-slab volumes, or the voxel image's);
/// - pressure drop: the difference of the cross-section means of p at the two planes, scaled to
///   the column length L; superficial velocity: sum u_y dx^3 over the column's volume between
///   them; permeability k = mu u0 L / dp (Darcy);
/// - mass flow through a cross-section in each reservoir, against the prescribed rate;
/// - steadiness: the pressure drop sampled every 5 steps (history_time, history_pressure_drop),
///   its relative change over the run's last fifth.
#include "../FlowCase.hpp"
#include <kernels/SlabSums.hpp>
#include <references/PackedBed.hpp>
#include <mpi.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace Isph {

struct PackedColumn {
  double radius = 0.0;                    ///< column radius R
  double length = 0.0;                    ///< L, the length the pressure drop is scaled to
  double bead_diameter = 0.0;             ///< d
  double mass_flow = 0.0;                 ///< prescribed, kg/s
  double density = 0.0, viscosity = 0.0;  ///< rho, kinematic nu
  double dx = 0.0;
  double planes[2] = {0.0, 0.0};      ///< the measuring planes (y), inside the packed section
  double reservoirs[2] = {0.0, 0.0};  ///< a cross-section in the inlet and in the outlet reservoir (y)
  double geometry_porosity = 0.0;     ///< of the sphere list (exact) or the voxel image between the planes
  double area() const { return M_PI * radius * radius; }
  double superficialVelocity() const { return mass_flow / (density * area()); }
};

class PackedBedReport : public CaseReference<3> {
public:
  explicit PackedBedReport(const PackedColumn& c) : c_(c) {}
  std::string describe() const override {
    return "none exact: the pressure drop against the Ergun, Carman-Kozeny and Eisfeld-Schnitzlein correlations at the measured porosity and the "
           "published table (error.bead_pack)";
  }
  void observe(MPI_Comm comm, const Particles<3>& P, double t) override {
    if (steps_++ % 5 == 0) history_.push_back({t, pressureDrop(comm, P)});
  }
  void report(YamlNode& e, MPI_Comm comm, const Particles<3>& P, double) const override {
    const SlabSum s1 = slab(comm, P, c_.planes[0]), s2 = slab(comm, P, c_.planes[1]);
    // the layers from one plane to the other, both included (half a spacing beyond each)
    const SlabSum region = sums(comm, P, c_.planes[0] - 0.5 * c_.dx, c_.planes[1] + 0.5 * c_.dx);
    const SlabSum in = slab(comm, P, c_.reservoirs[0]), out = slab(comm, P, c_.reservoirs[1]);
    const double between = c_.planes[1] - c_.planes[0] + c_.dx, cell = c_.dx * c_.dx * c_.dx;
    const double porosity = region.count * cell / (c_.area() * between);
    const double u0 = c_.superficialVelocity(), mu = c_.viscosity * c_.density;
    const double dp = dropOf(s1, s2), u_measured = region.u * cell / (c_.area() * between);
    YamlNode& b = e["bead_pack"];
    b["porosity"] = porosity;
    b["porosity_geometry"] = c_.geometry_porosity;
    b["superficial_velocity"] = u_measured;
    b["superficial_velocity_prescribed"] = u0;
    b["pressure_planes"] = std::to_string(c_.planes[0]) + " " + std::to_string(c_.planes[1]);
    b["pressure_gradient"] = dp / c_.length;
    b["pressure_drop"] = dp;
    b["permeability"] = mu * u0 * c_.length / dp;
    b["mass_flow_prescribed"] = c_.mass_flow;
    b["mass_flow_in"] = c_.density * in.u * cell / c_.dx;
    b["mass_flow_out"] = c_.density * out.u * cell / c_.dx;
    b["pressure_drop_change_last_fifth"] = lateChange();
    std::vector<std::string> times, drops;
    for (const auto& h : history_) {
      char t[32], v[32];
      std::snprintf(t, sizeof t, "%.6g", h[0]);
      std::snprintf(v, sizeof v, "%.6g", h[1]);
      times.push_back(t);
      drops.push_back(v);
    }
    b["history_time"].list(times);
    b["history_pressure_drop"].list(drops);
    const PackedBed::Bed bed{c_.bead_diameter, 2.0 * c_.radius, c_.length, porosity, u0, c_.density, mu};
    YamlNode& k = b["correlations"];
    k["ergun"] = PackedBed::ergun(bed);
    k["carman_kozeny"] = PackedBed::carmanKozeny(bed);
    k["eisfeld_schnitzlein"] = PackedBed::eisfeldSchnitzlein(bed);
    b["over_eisfeld_schnitzlein"] = dp / PackedBed::eisfeldSchnitzlein(bed);
    YamlNode& pub = b["published_pressure_drop"];
    for (const auto& r : PackedBed::published_drops) pub[r.code] = r.pascal;
    b["definition"] =
        "pressure_drop = (mean p at y1 - mean p at y2) L / (y2 - y1) over one-layer cross-sections of fluid particles; porosity = "
        "fluid particles dx^3 / (pi R^2 (y2 - y1 + dx)) over the layers from y1 to y2; permeability = mu u0 L / pressure_drop; correlations at that porosity and "
        "the prescribed u0 (../shared/REFERENCES.md §5)";
  }

private:
  static SlabSum sums(MPI_Comm comm, const Particles<3>& P, double lo, double hi) {
    SlabSum s = slabSums<ExecSpace, 3>(ExecSpace(), P.n_owned, Kokkos::View<const int*, MemSpace>(P.kind), ConstPointView<3, MemSpace>(P.x), 1, lo, hi,
                                       ConstScalarView<MemSpace>(P.p), ConstPointView<3, MemSpace>(P.u));
    MPI_Allreduce(MPI_IN_PLACE, &s.count, 3, MPI_DOUBLE, MPI_SUM, comm);
    return s;
  }
  SlabSum slab(MPI_Comm comm, const Particles<3>& P, double y) const { return sums(comm, P, y - 0.5 * c_.dx, y + 0.5 * c_.dx); }
  double dropOf(const SlabSum& a, const SlabSum& b) const {
    const double pa = a.count > 0 ? a.p / a.count : NAN, pb = b.count > 0 ? b.p / b.count : NAN;
    return (pa - pb) * c_.length / (c_.planes[1] - c_.planes[0]);
  }
  double pressureDrop(MPI_Comm comm, const Particles<3>& P) const { return dropOf(slab(comm, P, c_.planes[0]), slab(comm, P, c_.planes[1])); }
  /// |dp(end) - dp(at 80% of the run)| / dp(end), NaN with fewer than 5 samples.
  double lateChange() const {
    if (history_.size() < 5) return NAN;
    const auto& last = history_.back();
    const double t80 = 0.8 * last[0];
    std::size_t k = 0;
    while (k + 1 < history_.size() && history_[k + 1][0] <= t80) ++k;
    return std::abs(last[1] - history_[k][1]) / std::abs(last[1]);
  }

  PackedColumn c_;
  long long steps_ = 0;
  std::vector<std::array<double, 2>> history_;
};

}  // namespace Isph
