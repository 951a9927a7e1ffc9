// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Exact electric double layers (docs/REFERENCES.md §6), potentials in units of the
/// thermal voltage k_B T / z e, lengths as the deck's, y the distance from the wall at y = 0.
#include <Kokkos_Core.hpp>

namespace Isph {

/// A single plane wall at potential zeta over an unbounded electrolyte (Gouy-Chapman):
/// nonlinear psi = 4 artanh(tanh(zeta / 4) e^{-kappa y}); Debye-Hueckel psi = zeta e^{-kappa y}.
struct GouyChapman {
  double zeta = 1.0, kappa = 1.0;
  bool linear = false;
  template <int Dim> KOKKOS_INLINE_FUNCTION double potential(const double (&x)[Dim]) const {
    const double e = Kokkos::Experimental::exp(-kappa * x[1]);
    return linear ? zeta * e : 4.0 * Kokkos::Experimental::atanh(Kokkos::Experimental::tanh(0.25 * zeta) * e);
  }
};

/// Steady electro-osmotic flow between plates at y = 0 and H of the same zeta (Debye-Hueckel
/// layers), with an optional pressure-driven part (body force F along x):
///   psi = zeta cosh(kappa (y - H/2)) / cosh(kappa H / 2),
///   u = F y (H - y) / (2 nu) + U_eo (1 - psi / zeta),   U_eo = -eps zeta E / mu (Helmholtz-Smoluchowski).
struct DebyeHuckelEof {
  static constexpr int dim = 2;
  double kappa, H, U_eo, F, nu;
  KOKKOS_INLINE_FUNCTION double layer(double y) const {  // psi / zeta
    return Kokkos::Experimental::cosh(kappa * (y - 0.5 * H)) / Kokkos::Experimental::cosh(0.5 * kappa * H);
  }
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double, double (&u)[2]) const {
    u[0] = F * x[1] * (H - x[1]) / (2.0 * nu) + U_eo * (1.0 - layer(x[1]));
    u[1] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[2], double) const { return 0.0; }
  double speed() const { return (U_eo < 0 ? -U_eo : U_eo) + (F < 0 ? -F : F) * H * H / (8.0 * nu); }
};

/// Ajdari's cells (Phys. Rev. Lett. 75, 1995): Stokes flow between plates at y = 0 and H whose
/// Debye-Hueckel layers (thickness lambda) slip at u_s = U cos(k x) (U = -eps zeta_0 E / mu for
/// zeta = zeta_0 cos(k x) on both walls, in phase), periodic in x; the thin-layer solution to
/// first order in lambda (README, "Electrokinetics": the derivation), lambda = 0 its leading order.
/// Stream function (u = d/dy, v = -d/dx), eta = y - H/2, h = H/2:
///   Psi = f(eta) cos(k x) + lambda U cos(k x) (e^{-y/lambda} - e^{-(H-y)/lambda}),
///   f = a sinh(k eta) + b eta cosh(k eta), f(h) = lambda U, f'(h) = U:
///   a = U [lambda (cosh kh + kh sinh kh) - h cosh kh] / D,  b = U [sinh kh - lambda k cosh kh] / D,  D = sinh kh cosh kh - kh.
struct AjdariCells {
  static constexpr int dim = 2;
  double k, H, U, lambda = 0.0;
  KOKKOS_INLINE_FUNCTION void coefficients(double& a, double& b) const {
    const double h = 0.5 * H, ch = Kokkos::Experimental::cosh(k * h), sh = Kokkos::Experimental::sinh(k * h), D = sh * ch - k * h;
    a = U * (lambda * (ch + k * h * sh) - h * ch) / D;
    b = U * (sh - lambda * k * ch) / D;
  }
  /// The inner layers' e^{-y/lambda} and e^{-(H-y)/lambda} (0 at leading order).
  KOKKOS_INLINE_FUNCTION void layers(double y, double& lower, double& upper) const {
    lower = lambda > 0.0 ? Kokkos::Experimental::exp(-y / lambda) : 0.0;
    upper = lambda > 0.0 ? Kokkos::Experimental::exp(-(H - y) / lambda) : 0.0;
  }
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double, double (&u)[2]) const {
    double a, b, lo, up;
    coefficients(a, b);
    layers(x[1], lo, up);
    const double eta = x[1] - 0.5 * H, ce = Kokkos::Experimental::cosh(k * eta), se = Kokkos::Experimental::sinh(k * eta);
    const double f = a * se + b * eta * ce, df = a * k * ce + b * (ce + k * eta * se);
    const double c = Kokkos::Experimental::cos(k * x[0]), s = Kokkos::Experimental::sin(k * x[0]);
    u[0] = df * c - U * c * (lo + up);
    u[1] = k * f * s + lambda * U * k * s * (lo - up);
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[2], double) const { return 0.0; }
  double speed() const { return U < 0 ? -U : U; }
};

}  // namespace Isph
