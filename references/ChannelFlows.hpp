// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Exact solutions of walled flows started from rest (docs/REFERENCES.md §4), for the
/// validation scenes' error reports. Walls at y = 0 and y = H; the flow is along x (2D) or z (duct).
#include <Kokkos_Core.hpp>

namespace Isph {

/// Poiseuille start-up under a body force F along x:
/// u = F y (H - y) / (2 nu) - sum_n 4 F H^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / H) e^{-(2n+1)^2 pi^2 nu t / H^2}.
struct PoiseuilleStartup {
  static constexpr int dim = 2;
  double F, nu, H;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double t, double (&u)[2]) const {
    const double y = x[1];
    double v = F * y * (H - y) / (2.0 * nu);
    for (int n = 0; n < 200; ++n) {
      const double k = 2 * n + 1, e = Kokkos::Experimental::exp(-k * k * M_PI * M_PI * nu * t / (H * H));
      if (e < 1e-300) break;
      v -= 4.0 * F * H * H / (nu * M_PI * M_PI * M_PI * k * k * k) * Kokkos::Experimental::sin(k * M_PI * y / H) * e;
    }
    u[0] = v;
    u[1] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[2], double) const { return 0.0; }
  double speed() const { return F * H * H / (8.0 * nu); }
};

/// Couette start-up, the upper wall moved at V0 from t = 0:
/// u = V0 y / H + sum_{n>=1} (2 V0 / (n pi)) (-1)^n sin(n pi y / H) e^{-nu n^2 pi^2 t / H^2}.
struct CouetteStartup {
  static constexpr int dim = 2;
  double V0, nu, H;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double t, double (&u)[2]) const {
    const double y = x[1];
    double v = V0 * y / H;
    for (int n = 1; n < 2000; ++n) {
      const double e = Kokkos::Experimental::exp(-nu * n * n * M_PI * M_PI * t / (H * H));
      if (e < 1e-16) break;
      v += 2.0 * V0 / (n * M_PI) * (n % 2 ? -1.0 : 1.0) * Kokkos::Experimental::sin(n * M_PI * y / H) * e;
    }
    u[0] = v;
    u[1] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[2], double) const { return 0.0; }
  double speed() const { return V0; }
};

/// Steady Poiseuille flow of mean velocity U between plates y = 0 and y = H, from an inflow at
/// x = 0 to an outflow at x = L held at p = 0 (density rho): u = 6 U y (H - y) / H^2,
/// p = 12 rho nu U (L - x) / H^2.
struct OpenPoiseuille {
  static constexpr int dim = 2;
  double U, nu, rho, H, L;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double, double (&u)[2]) const {
    u[0] = 6.0 * U * x[1] * (H - x[1]) / (H * H);
    u[1] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&x)[2], double) const { return 12.0 * rho * nu * U * (L - x[0]) / (H * H); }
  double speed() const { return 1.5 * U; }
};

/// Steady Poiseuille flow with the Robin (partial slip) condition -du/dn = beta u on both plates:
/// u = F / (2 nu) [y (H - y) + H / beta].
struct SlipPoiseuille {
  static constexpr int dim = 2;
  double F, nu, H, beta;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double, double (&u)[2]) const {
    u[0] = F / (2.0 * nu) * (x[1] * (H - x[1]) + H / beta);
    u[1] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[2], double) const { return 0.0; }
  double speed() const { return F / (2.0 * nu) * (H * H / 4.0 + H / beta); }
};

/// Start-up flow in the duct [0, W] x [0, H] (periodic along z) under a body force F along z:
/// u_z = sum_{m, n odd} 16 F / (pi^2 m n nu l_mn) (1 - e^{-nu l_mn t}) sin(m pi x / W) sin(n pi y / H),
/// l_mn = pi^2 (m^2 / W^2 + n^2 / H^2).
struct DuctStartup {
  static constexpr int dim = 3;
  double F, nu, W, H;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[3], double t, double (&u)[3]) const {
    double v = 0.0;
    for (int m = 1; m < 120; m += 2)
      for (int n = 1; n < 120; n += 2) {
        const double l = M_PI * M_PI * (m * m / (W * W) + n * n / (H * H));
        v += 16.0 * F / (M_PI * M_PI * m * n * nu * l) * (1.0 - Kokkos::Experimental::exp(-nu * l * t)) * Kokkos::Experimental::sin(m * M_PI * x[0] / W) *
             Kokkos::Experimental::sin(n * M_PI * x[1] / H);
      }
    u[0] = u[1] = 0.0;
    u[2] = v;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[3], double) const { return 0.0; }
  /// The steady centreline velocity.
  double speed() const {
    double u[3];
    const double c[3] = {0.5 * W, 0.5 * H, 0.0};
    velocity(c, 1e30, u);
    return u[2];
  }
};

}  // namespace Isph
