// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A droplet's pressure inside and far outside: counts and sums of p over the owned
/// particles within r_in of the centre and beyond r_out (distances to the nearest periodic
/// image in a box of side `length`); its colour and moments; the second fluid's volume,
/// centroid, mean velocity and interface measure (secondFluidSums, the multiphase piece's
/// history); and a layered interface's colour and Fourier mode (layerColour, layerMode: the
/// Rayleigh-Taylor instability).
#include "FieldSums.hpp"
#include "Types.hpp"

namespace Isph {

struct DropletSumFields {
  double inside = 0.0, p_inside = 0.0, outside = 0.0, p_outside = 0.0;
};
using DropletSums = FieldSums<DropletSumFields>;

template <class ExecSpace, int Dim>
DropletSums dropletSums(const ExecSpace& space, int n, const double (&centre)[Dim], double length, double r_in, double r_out,
                        const ConstPointView<Dim, typename ExecSpace::memory_space>& x, const ConstScalarView<typename ExecSpace::memory_space>& p) {
  struct Centre {
    double c[Dim];
  } c;
  for (int d = 0; d < Dim; ++d) c.c[d] = centre[d];
  DropletSums s;
  Kokkos::parallel_reduce(
      "Isph::DropletSums", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, DropletSums& a) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          double e = x(i, d) - c.c[d];
          e -= length * Kokkos::Experimental::floor(e / length + 0.5);
          r2 += e * e;
        }
        if (r2 < r_in * r_in) {
          a.inside += 1.0;
          a.p_inside += p(i);
        } else if (r2 > r_out * r_out) {
          a.outside += 1.0;
          a.p_outside += p(i);
        }
      },
      Kokkos::Sum<DropletSums>(s));
  return s;
}

/// Colour 1 within r < radius (1 + mode_amplitude cos(mode theta)) of the centre (the droplet;
/// theta the angle in the x-y plane), 0 elsewhere, for the first n particles.
template <class ExecSpace, int Dim>
void dropletColour(const ExecSpace& space, int n, const double (&centre)[Dim], double radius, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                   const ScalarView<typename ExecSpace::memory_space>& colour, int mode = 0, double mode_amplitude = 0.0) {
  struct Centre {
    double c[Dim];
  } c;
  for (int d = 0; d < Dim; ++d) c.c[d] = centre[d];
  Kokkos::parallel_for(
      "Isph::DropletColour", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) r2 += (x(i, d) - c.c[d]) * (x(i, d) - c.c[d]);
        const double theta = Kokkos::Experimental::atan2(x(i, 1) - c.c[1], x(i, 0) - c.c[0]);
        const double r = radius * (1.0 + mode_amplitude * Kokkos::Experimental::cos(mode * theta));
        colour(i) = r2 < r * r ? 1.0 : 0.0;
      });
}

struct DropletMomentFields {
  double volume = 0.0, x = 0.0, y = 0.0, xx = 0.0, yy = 0.0;
};
using DropletMoments = FieldSums<DropletMomentFields>;

/// The droplet's (colour 1) volume, first and second moments in the x-y plane over the first n
/// particles: its centroid and its deformation (I_xx - I_yy) / (I_xx + I_yy) follow from them.
template <class ExecSpace, int Dim>
DropletMoments dropletMoments(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                              const ConstScalarView<typename ExecSpace::memory_space>& volume,
                              const ConstScalarView<typename ExecSpace::memory_space>& colour) {
  DropletMoments m;
  Kokkos::parallel_reduce(
      "Isph::DropletMoments", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, DropletMoments& a) {
        const double v = volume(i) * colour(i), px = x(i, 0), py = x(i, 1);
        a.volume += v;
        a.x += v * px;
        a.y += v * py;
        a.xx += v * px * px;
        a.yy += v * py * py;
      },
      Kokkos::Sum<DropletMoments>(m));
  return m;
}

struct SecondFluidFields {
  double volume = 0.0, x[3] = {0.0, 0.0, 0.0}, u[3] = {0.0, 0.0, 0.0}, interface = 0.0;
};
using SecondFluidSums = FieldSums<SecondFluidFields>;

/// Over the first n particles (the owned fluid): the second fluid's (colour 1) volume, the sums
/// of its positions and velocities (centroid and mean velocity when divided by the volume), and
/// the interface's measure sum V |grad c~| (the co-area formula: the mean length, in 3D area, of
/// the smoothed colour's level sets between 0 and 1; `normal` is grad c~).
template <class ExecSpace, int Dim>
SecondFluidSums secondFluidSums(const ExecSpace& space, int n, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                                const ConstPointView<Dim, typename ExecSpace::memory_space>& u, const ConstScalarView<typename ExecSpace::memory_space>& volume,
                                const ConstScalarView<typename ExecSpace::memory_space>& colour,
                                const ConstPointView<Dim, typename ExecSpace::memory_space>& normal) {
  SecondFluidSums m;
  Kokkos::parallel_reduce(
      "Isph::SecondFluidSums", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, SecondFluidSums& a) {
        const double v = volume(i) * colour(i);
        double g2 = 0.0;
        a.volume += v;
        for (int d = 0; d < Dim; ++d) {
          a.x[d] += v * x(i, d);
          a.u[d] += v * u(i, d);
          g2 += normal(i, d) * normal(i, d);
        }
        a.interface += volume(i) * Kokkos::Experimental::sqrt(g2);
      },
      Kokkos::Sum<SecondFluidSums>(m));
  return m;
}

/// Colour 1 above y = level + amplitude cos(k x) (the upper fluid), 0 below, for the first n particles.
template <class ExecSpace, int Dim>
void layerColour(const ExecSpace& space, int n, double level, double amplitude, double k, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                 const ScalarView<typename ExecSpace::memory_space>& colour) {
  Kokkos::parallel_for(
      "Isph::LayerColour", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i) { colour(i) = x(i, 1) > level + amplitude * Kokkos::Experimental::cos(k * x(i, 0)) ? 1.0 : 0.0; });
}

/// The inviscid linear mode of a flat interface at y = level moving at v0 cos(k x): u = grad phi,
/// phi = -+ (v0 / k) e^{-k |y - level|} cos(k x) above / below (divergence free; the tangential
/// velocity jumps across the interface), for the first n particles (the fluid).
template <class ExecSpace, int Dim>
void layerModeVelocity(const ExecSpace& space, int n, double level, double k, double v0, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                       const PointView<Dim, typename ExecSpace::memory_space>& u) {
  Kokkos::parallel_for(
      "Isph::LayerModeVelocity", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        const double dy = x(i, 1) - level, e = v0 * Kokkos::Experimental::exp(-k * Kokkos::Experimental::fabs(dy));
        u(i, 0) = (dy > 0.0 ? e : -e) * Kokkos::Experimental::sin(k * x(i, 0));
        u(i, 1) = e * Kokkos::Experimental::cos(k * x(i, 0));
      });
}

/// A layered interface y = level + eta(x) over the first n particles (the owned fluid): mode =
/// sum V c cos(k x), so that eta's cos(k x) amplitude is -2 mode / width over whole periods of
/// the width; the lowest y of the upper fluid (colour 1: the spike's tip) and the highest of the
/// lower one (the bubble's tip).
struct LayerMode {
  double mode = 0.0, spike = 0.0, bubble = 0.0;
};
template <class ExecSpace, int Dim>
LayerMode layerMode(const ExecSpace& space, int n, double k, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                    const ConstScalarView<typename ExecSpace::memory_space>& volume, const ConstScalarView<typename ExecSpace::memory_space>& colour) {
  LayerMode m;
  Kokkos::parallel_reduce(
      "Isph::LayerMode", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) { a += volume(i) * colour(i) * Kokkos::Experimental::cos(k * x(i, 0)); }, m.mode);
  Kokkos::parallel_reduce(
      "Isph::LayerMode::spike", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) { a = colour(i) > 0.5 && x(i, 1) < a ? x(i, 1) : a; }, Kokkos::Min<double>(m.spike));
  Kokkos::parallel_reduce(
      "Isph::LayerMode::bubble", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, double& a) { a = colour(i) < 0.5 && x(i, 1) > a ? x(i, 1) : a; }, Kokkos::Max<double>(m.bubble));
  return m;
}

}  // namespace Isph
