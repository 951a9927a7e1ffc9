// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Solids as data: planes (half-spaces), boxes, circles/cylinders and spheres, each with a
/// wall velocity and a slip (Robin) coefficient. The geometry answers one question per point:
/// the signed distance to the nearest solid surface (> 0 in the fluid), that solid, and the
/// surface normal (out of the solid). A voxel image would answer it from a distance transform.
#include "Config.hpp"
#include <kernels/Box.hpp>
#include <vector>

namespace Isph {

struct Solid {
  enum Type : int { Plane = 0, BoxSolid = 1, Cylinder = 2, Sphere = 3 };
  int type = Plane;
  double a[3] = {0, 0, 0};  ///< Plane: a point on it; BoxSolid: lower corner; Cylinder, Sphere: centre
  double b[3] = {0, 0, 0};  ///< Plane: unit normal into the fluid; BoxSolid: upper corner; Cylinder (3D): unit axis
  double radius = 0.0;
  double velocity[3] = {0, 0, 0};  ///< wall velocity (tangential motion of a fixed surface)
  double slip = -1.0;              ///< Robin coefficient beta (1/length); < 0: no-slip
};

template <int Dim> struct SurfacePoint {
  double distance;  ///< signed: > 0 outside every solid
  int solid;        ///< the nearest solid (-1: none)
  double normal[Dim];
};

template <int Dim> class Geometry {
public:
  Geometry(const std::vector<Solid>& solids, const Box<Dim>& box) : box_(box), solids_("Isph::Geometry::solids", solids.size()) {
    auto host = Kokkos::create_mirror_view(solids_);
    for (std::size_t k = 0; k < solids.size(); ++k) host(k) = solids[k];
    Kokkos::deep_copy(solids_, host);
    n_ = static_cast<int>(solids.size());
  }
  int size() const { return n_; }

  /// The surface a point belongs to (callable in kernels through a copy of the Geometry): outside
  /// every solid, the nearest one; inside one or more, the one whose surface is closest (so that
  /// where solids overlap, e.g. the corners of a cavity, each site joins the wall nearest to it,
  /// ties to the solid listed first).
  KOKKOS_INLINE_FUNCTION SurfacePoint<Dim> nearest(const double (&x)[Dim]) const {
    SurfacePoint<Dim> best{1e300, -1, {}};
    bool inside = false;
    for (int k = 0; k < n_; ++k) {
      double n[Dim];
      const double d = distance(solids_(k), x, n);
      const bool better = d <= 0.0 ? (!inside || d > best.distance) : (!inside && d < best.distance);
      if (better) {
        inside = inside || d <= 0.0;
        best.distance = d;
        best.solid = k;
        for (int c = 0; c < Dim; ++c) best.normal[c] = n[c];
      }
    }
    return best;
  }
  Kokkos::View<const Solid*, MemSpace> solids() const { return solids_; }

private:
  /// Signed distance to one solid (> 0 outside) and the unit normal out of it.
  KOKKOS_INLINE_FUNCTION double distance(const Solid& s, const double (&x)[Dim], double (&n)[Dim]) const {
    double r[Dim];
    for (int c = 0; c < Dim; ++c) r[c] = x[c] - s.a[c];
    if (s.type == Solid::Plane) {
      double d = 0.0;
      for (int c = 0; c < Dim; ++c) {
        d += r[c] * s.b[c];
        n[c] = s.b[c];
      }
      return d;
    }
    if (s.type == Solid::BoxSolid) {  // exact box distance, outside and inside
      double q[Dim], outside = 0.0, inside = -1e300;
      int arg = 0;
      for (int c = 0; c < Dim; ++c) {
        const double lo = s.a[c] - x[c], hi = x[c] - s.b[c];
        q[c] = lo > hi ? lo : hi;
        if (q[c] > inside) {
          inside = q[c];
          arg = c;
        }
        if (q[c] > 0.0) outside += q[c] * q[c];
      }
      if (outside > 0.0) {
        const double d = Math::sqrt(outside);
        for (int c = 0; c < Dim; ++c) n[c] = q[c] > 0.0 ? (x[c] > s.b[c] ? q[c] : -q[c]) / d : 0.0;
        return d;
      }
      for (int c = 0; c < Dim; ++c) n[c] = 0.0;
      n[arg] = x[arg] > 0.5 * (s.a[arg] + s.b[arg]) ? 1.0 : -1.0;
      return inside;
    }
    // cylinder and sphere: the nearest periodic image of the centre
    for (int c = 0; c < Dim; ++c)
      if (box_.periodic[c]) {
        const double L = box_.length(c);
        r[c] -= L * Kokkos::Experimental::floor(r[c] / L + 0.5);
      }
    if (s.type == Solid::Cylinder && Dim == 3) {  // remove the axial part
      double ra = 0.0;
      for (int c = 0; c < Dim; ++c) ra += r[c] * s.b[c];
      for (int c = 0; c < Dim; ++c) r[c] -= ra * s.b[c];
    }
    double rn = 0.0;
    for (int c = 0; c < Dim; ++c) rn += r[c] * r[c];
    rn = Math::sqrt(rn);
    for (int c = 0; c < Dim; ++c) n[c] = rn > 0.0 ? r[c] / rn : (c == 0 ? 1.0 : 0.0);
    return rn - s.radius;
  }

  Box<Dim> box_;
  Kokkos::View<Solid*, MemSpace> solids_;
  int n_ = 0;
};

} // namespace Isph
