// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Exact solutions of the incompressible Navier-Stokes equations in periodic boxes, for
/// initial conditions and for every run's error report (docs/REFERENCES.md §4), in a box of side
/// 2 pi / k (k = 1: the references' [0, 2 pi]^d).
#include <Kokkos_Core.hpp>

namespace Isph {

/// 2D Taylor-Green vortex: u = U e^{-2 nu k^2 t} (sin kx cos ky, -cos kx sin ky),
/// p = rho U^2/4 e^{-4 nu k^2 t} (cos 2kx + cos 2ky).
struct TaylorGreen {
  static constexpr int dim = 2;
  double U, nu, rho, k = 1.0;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[2], double t, double (&u)[2]) const {
    const double a = U * Kokkos::Experimental::exp(-2.0 * nu * k * k * t);
    u[0] = a * Kokkos::Experimental::sin(k * x[0]) * Kokkos::Experimental::cos(k * x[1]);
    u[1] = -a * Kokkos::Experimental::cos(k * x[0]) * Kokkos::Experimental::sin(k * x[1]);
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&x)[2], double t) const {
    return 0.25 * rho * U * U * Kokkos::Experimental::exp(-4.0 * nu * k * k * t) *
           (Kokkos::Experimental::cos(2.0 * k * x[0]) + Kokkos::Experimental::cos(2.0 * k * x[1]));
  }
  double speed() const { return U; }
};

/// 3D decaying ABC (Beltrami) flow:
/// u = (A sin kz + C cos ky, B sin kx + A cos kz, C sin ky + B cos kx) e^{-nu k^2 t}, p = -rho |u|^2 / 2.
struct AbcFlow {
  static constexpr int dim = 3;
  double A, B, C, nu, rho, k = 1.0;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&x)[3], double t, double (&u)[3]) const {
    const double e = Kokkos::Experimental::exp(-nu * k * k * t);
    using Kokkos::Experimental::cos;
    using Kokkos::Experimental::sin;
    u[0] = e * (A * sin(k * x[2]) + C * cos(k * x[1]));
    u[1] = e * (B * sin(k * x[0]) + A * cos(k * x[2]));
    u[2] = e * (C * sin(k * x[1]) + B * cos(k * x[0]));
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&x)[3], double t) const {
    double u[3];
    velocity(x, t, u);
    return -0.5 * rho * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
  double speed() const { return Kokkos::Experimental::fabs(A) + Kokkos::Experimental::fabs(B) + Kokkos::Experimental::fabs(C); }
};

}  // namespace Isph
