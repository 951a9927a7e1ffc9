// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Packed-bed pressure-drop correlations (../shared/REFERENCES.md §5) and the published
/// bead-pack table (Yang et al., Adv. Water Resour. 95, 2016; the seed's ISPH benchmark). All in
/// SI units: the pressure drop over a length L of a bed of spheres of diameter d and porosity eps
/// in a column of diameter D, at superficial velocity u0, density rho and dynamic viscosity mu.
#include <cmath>

namespace Isph::PackedBed {

struct Bed {
  double d, D, L, eps, u0, rho, mu;
};

/// Ergun: dp/L = 150 mu u0 (1-eps)^2 / (eps^3 d^2) + 1.75 rho u0^2 (1-eps) / (eps^3 d).
inline double ergun(const Bed& b) {
  const double e3 = b.eps * b.eps * b.eps, s = 1.0 - b.eps;
  return b.L * (150.0 * b.mu * b.u0 * s * s / (e3 * b.d * b.d) + 1.75 * b.rho * b.u0 * b.u0 * s / (e3 * b.d));
}

/// Carman-Kozeny: dp/L = 180 mu u0 (1-eps)^2 / (eps^3 d^2).
inline double carmanKozeny(const Bed& b) {
  const double s = 1.0 - b.eps;
  return b.L * 180.0 * b.mu * b.u0 * s * s / (b.eps * b.eps * b.eps * b.d * b.d);
}

/// Eisfeld & Schnitzlein (Chem. Eng. Sci. 56, 2001), wall-corrected, spheres:
/// psi = dp d eps^3 / (L rho u0^2 (1-eps)) = K1 A_w^2 / Re_m + A_w / B_w, Re_m = rho u0 d / (mu (1-eps)),
/// A_w = 1 + 2 / (3 (D/d) (1-eps)), B_w = [k1 (d/D)^2 + k2]^2, K1 = 154, k1 = 1.15, k2 = 0.87.
inline double eisfeldSchnitzlein(const Bed& b) {
  const double s = 1.0 - b.eps, re = b.rho * b.u0 * b.d / (b.mu * s);
  const double aw = 1.0 + 2.0 / (3.0 * (b.D / b.d) * s), bw = std::pow(1.15 * (b.d / b.D) * (b.d / b.D) + 0.87, 2);
  const double psi = 154.0 * aw * aw / re + aw / bw;
  return psi * b.L * b.rho * b.u0 * b.u0 * s / (b.d * b.eps * b.eps * b.eps);
}

/// The published pressure drops over L = 12.8 mm (Pa), as the issue quotes the table (two LBM
/// values; TETHYS at 40 and 20 um); 14.29 Pa is doubtful (../shared/data/beadpack/README.md).
struct PublishedDrop {
  const char* code;
  double pascal;
};
inline constexpr PublishedDrop published_drops[] = {{"reference", 14.29},   {"StarCCM+", 13.61}, {"ISPH", 13.26}, {"TETHYS 40um", 13.32},
                                                    {"TETHYS 20um", 13.19}, {"LBM a", 15.20},    {"LBM b", 16.26}};
/// The published costs: wall hours on a number of cores (the LBM: one GPU, counted 0), at 40 um unless named.
struct PublishedCost {
  const char* code;
  double hours, cores;
};
inline constexpr PublishedCost published_costs[] = {
    {"StarCCM+", 15.0, 4.0}, {"TETHYS", 4.0, 480.0}, {"LBM (one GPU)", 4.5, 0.0}, {"ISPH", 0.17, 960.0}, {"ISPH 20um", 0.21, 7680.0}};

}  // namespace Isph::PackedBed
