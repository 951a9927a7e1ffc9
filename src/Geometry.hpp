// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Solids as data: planes (half-spaces), boxes, circles/cylinders, spheres and tubes (the
/// outside of a circle or 3D cylinder: fluid within, e.g. a packed column's wall), each with a
/// wall velocity and a slip (Robin) coefficient. The geometry answers one question per point:
/// the signed distance to the nearest solid surface (> 0 in the fluid), that solid, and the
/// surface normal (out of the solid). A voxel image would answer it from a distance transform.
#include "Config.hpp"
#include <kernels/Box.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

namespace Isph {

struct Solid {
  enum Type : int { Plane = 0, BoxSolid = 1, Cylinder = 2, Sphere = 3, Tube = 4, Voxels = 5 };
  int type = Plane;
  double a[3] = {0, 0, 0};  ///< Plane: a point on it; BoxSolid: lower corner; Cylinder, Sphere, Tube: centre (a point on the axis)
  double b[3] = {0, 0, 0};  ///< Plane: unit normal into the fluid; BoxSolid: upper corner; Cylinder, Tube (3D): unit axis
  double radius = 0.0;
  double velocity[3] = {0, 0, 0};  ///< wall velocity (tangential motion of a fixed surface); inflow: the mean velocity
  double slip = -1.0;              ///< Robin coefficient beta (1/length); < 0: no-slip
  /// What its boundary particles are: 1 a wall (Kind::Wall), or a plane's open boundary:
  /// 2 inflow, 3 outflow (Kind::Inflow, Kind::Outflow; src/Particles.hpp).
  int kind = 1;
  /// Inflow profile: 0 uniform (plug); 1 a slot's developed profile across [span[0], span[1]]
  /// along direction `across`, 1.5 (1 - s^2) times `velocity`, s in [-1, 1] (the same mean).
  int profile = 0;
  int across = 1;
  double span[2] = {0.0, 1.0};

  /// The inflow velocity's factor at x (outside the span: the parabola continued, as a mirror would).
  template <int Dim> KOKKOS_INLINE_FUNCTION double profileFactor(const double (&x)[Dim]) const {
    if (profile == 0 || across < 0 || across >= Dim) return 1.0;
    const double s = (2.0 * x[across] - span[0] - span[1]) / (span[1] - span[0]);
    return 1.5 * (1.0 - s * s);
  }
};

/// A voxel image's signed distance at its voxel centres (src/VoxelImage.hpp), x fastest, for the
/// one Solid::Voxels entry of a 3D geometry (its kind, velocity and slip).
struct VoxelField {
  Kokkos::View<const float*, MemSpace> phi;
  int n[3] = {0, 0, 0};
  double h = 1.0;
  double origin[3] = {0, 0, 0};  ///< centre of voxel (0, 0, 0)
};

template <int Dim> struct SurfacePoint {
  double distance;  ///< signed: > 0 outside every solid
  int solid;        ///< the nearest solid (-1: none)
  double normal[Dim];
};

/// Many round solids (a bead pack) are binned on a grid of cells at least (largest radius +
/// `reach`) wide, so that a point looks only at the 3^Dim cells around it: every solid it is
/// inside of, or within `reach` of, has its centre there. Planes, boxes and 3D cylinders (not
/// local) are always looked at. The answer for a point further than `reach` outside every solid
/// is then "fluid" with an upper bound of its distance, which is all the lattice needs.
template <int Dim> class Geometry {
public:
  /// `voxels`: the field of the solids' Solid::Voxels entry, if any (3D).
  Geometry(const std::vector<Solid>& solids, const Box<Dim>& box, double reach = 0.0, const VoxelField& voxels = {})
      : box_(box), solids_("Isph::Geometry::solids", solids.size()), voxels_(voxels) {
    auto host = Kokkos::create_mirror_view(solids_);
    for (std::size_t k = 0; k < solids.size(); ++k) host(k) = solids[k];
    Kokkos::deep_copy(solids_, host);
    n_ = static_cast<int>(solids.size());
    std::vector<int> always, round;
    double rmax = 0.0;
    for (int k = 0; k < n_; ++k) {
      const bool local = solids[k].type == Solid::Sphere || (solids[k].type == Solid::Cylinder && Dim == 2);
      (local ? round : always).push_back(k);
      if (local) rmax = std::max(rmax, solids[k].radius);
    }
    constexpr std::size_t bin_above = 16;  // a few solids: looking at all of them is cheaper
    std::vector<int> offsets(1, 0), members;
    if (round.size() > bin_above && reach > 0.0) {
      long long cells = 1;
      for (int d = 0; d < Dim; ++d) {
        cells_[d] = std::max(1, static_cast<int>(std::floor(box.length(d) / (rmax + reach))));
        cells *= cells_[d];
      }
      std::vector<std::vector<int>> bins(cells);
      for (int k : round) bins[cellOf(solids[k].a)].push_back(k);
      for (const auto& b : bins) {
        members.insert(members.end(), b.begin(), b.end());
        offsets.push_back(static_cast<int>(members.size()));
      }
      binned_ = true;
    } else {
      always.insert(always.end(), round.begin(), round.end());
    }
    always_ = toDevice("Isph::Geometry::always", always);
    bin_offsets_ = toDevice("Isph::Geometry::binOffsets", offsets);
    bin_members_ = toDevice("Isph::Geometry::binMembers", members);
  }
  int size() const { return n_; }
  bool binned() const { return binned_; }

  /// The surface a point belongs to (callable in kernels through a copy of the Geometry): outside
  /// every solid, the nearest one; inside one or more, the one whose surface is closest (so that
  /// where solids overlap, e.g. the corners of a cavity, each site joins the wall nearest to it,
  /// ties to the solid listed first).
  KOKKOS_INLINE_FUNCTION SurfacePoint<Dim> nearest(const double (&x)[Dim]) const {
    SurfacePoint<Dim> best{1e300, -1, {}};
    bool inside = false;
    auto consider = [&](int k) {
      double n[Dim];
      const double d = distance(solids_(k), x, n);
      const bool better = d <= 0.0 ? (!inside || d > best.distance || (d == best.distance && k < best.solid))
                                   : (!inside && (d < best.distance || (d == best.distance && k < best.solid)));
      if (better) {
        inside = inside || d <= 0.0;
        best.distance = d;
        best.solid = k;
        for (int c = 0; c < Dim; ++c) best.normal[c] = n[c];
      }
    };
    for (size_t a = 0; a < always_.extent(0); ++a) consider(always_(a));
    if (binned_) {
      int home[Dim];
      cellCoordinates(x, home);
      for (int code = 0; code < Box<Dim>::numShifts(); ++code) {  // the 3^Dim cells around x
        long long cell = 0, stride = 1;
        bool skip = false;
        for (int d = 0; d < Dim; ++d) {
          int c = home[d] + Box<Dim>::shiftComponent(code, d);
          if (box_.periodic[d])
            c = (c % cells_[d] + cells_[d]) % cells_[d];
          else if (c < 0 || c >= cells_[d])
            skip = true;
          cell += c * stride;
          stride *= cells_[d];
        }
        if (skip) continue;
        for (int m = bin_offsets_(cell); m < bin_offsets_(cell + 1); ++m) consider(bin_members_(m));
      }
    }
    return best;
  }
  Kokkos::View<const Solid*, MemSpace> solids() const { return solids_; }

private:
  template <class T> static Kokkos::View<const T*, MemSpace> toDevice(const char* label, const std::vector<T>& v) {
    Kokkos::View<T*, MemSpace> d(std::string(label), v.size());
    auto h = Kokkos::create_mirror_view(d);
    for (std::size_t k = 0; k < v.size(); ++k) h(k) = v[k];
    Kokkos::deep_copy(d, h);
    return d;
  }
  KOKKOS_INLINE_FUNCTION void cellCoordinates(const double* x, int (&c)[Dim]) const {
    for (int d = 0; d < Dim; ++d) {
      double t = (x[d] - box_.lo[d]) / box_.length(d);
      if (box_.periodic[d]) t -= Kokkos::Experimental::floor(t);
      int k = static_cast<int>(t * cells_[d]);
      c[d] = k < 0 ? 0 : (k >= cells_[d] ? cells_[d] - 1 : k);
    }
  }
  long long cellOf(const double* x) const {
    int c[Dim];
    cellCoordinates(x, c);
    long long cell = 0, stride = 1;
    for (int d = 0; d < Dim; ++d) {
      cell += c[d] * stride;
      stride *= cells_[d];
    }
    return cell;
  }

  /// The voxel field's trilinear interpolant at x (clamped to the image), in voxel-centre units.
  KOKKOS_INLINE_FUNCTION double voxelPhi(const double (&x)[Dim]) const {
    int i0[3];
    double t[3];
    for (int c = 0; c < 3; ++c) {
      const double g = c < Dim ? (x[c] - voxels_.origin[c]) / voxels_.h : 0.0;
      const double top = voxels_.n[c] - 1;
      const double gc = g < 0.0 ? 0.0 : (g > top ? top : g);
      i0[c] = static_cast<int>(Kokkos::Experimental::floor(gc));
      if (i0[c] >= voxels_.n[c] - 1) i0[c] = voxels_.n[c] > 1 ? voxels_.n[c] - 2 : 0;
      t[c] = voxels_.n[c] > 1 ? gc - i0[c] : 0.0;
    }
    double v = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      long long idx = 0, stride = 1;
      double wgt = 1.0;
      for (int c = 0; c < 3; ++c) {
        const int up = (corner >> c) & 1;
        const int i = voxels_.n[c] > 1 ? i0[c] + up : 0;
        wgt *= up ? t[c] : 1.0 - t[c];
        idx += i * stride;
        stride *= voxels_.n[c];
      }
      if (wgt != 0.0) v += wgt * voxels_.phi(idx);
    }
    return v;
  }

  /// The gradient of voxelPhi at x (central differences a voxel either side: over half a voxel
  /// the normals around a sphere of 10 voxels were 8.9 degrees off on average, here 6.4);
  /// returns |g|^2.
  KOKKOS_INLINE_FUNCTION double voxelGradient(const double (&x)[Dim], double (&g)[Dim]) const {
    const double step = voxels_.h;
    double len2 = 0.0;
    for (int c = 0; c < Dim; ++c) {
      double a[Dim], b[Dim];
      for (int e = 0; e < Dim; ++e) a[e] = b[e] = x[e];
      a[c] += step;
      b[c] -= step;
      g[c] = (voxelPhi(a) - voxelPhi(b)) / (2.0 * step);
      len2 += g[c] * g[c];
    }
    return len2;
  }

  /// The voxel image's signed distance at x and the unit normal out of its solid: the distance
  /// to the zero level set of the interpolated field, found by closest-point steps
  /// y <- y - phi(y) grad phi / |grad phi|^2 from x. The field itself (the distance to the other
  /// phase's nearest voxel centre less half a voxel) is exact where the surface lies along the
  /// voxel faces but short where it is oblique to them, the nearest centre of the other phase
  /// lying beside the normal: the bead pack's voxel wall particles sat 0.13-0.22 voxels too
  /// shallow, and the CI slab's pressure drop came out 5.8% below the spheres'. Its zero level
  /// set (midway between the two phases' centres) is unbiased. The normal is the field's
  /// gradient at x. A point whose steps do not reach the surface (a ridge of the field between
  /// two solids) keeps the field's value.
  KOKKOS_INLINE_FUNCTION double voxelDistance(const double (&x)[Dim], double (&n)[Dim]) const {
    const double h = voxels_.h, phi0 = voxelPhi(x);
    double y[Dim], g[Dim], phi = phi0;
    double g2 = voxelGradient(x, g);  // x's gradient: its normal and the first step's
    const double len = Math::sqrt(g2);
    for (int c = 0; c < Dim; ++c) {
      n[c] = len > 0.0 ? g[c] / len : (c == 0 ? 1.0 : 0.0);
      y[c] = x[c];
    }
    for (int it = 0; it < 12 && Kokkos::Experimental::fabs(phi) > 1e-4 * h; ++it) {
      if (it > 0) g2 = voxelGradient(y, g);
      if (!(g2 > 1e-4)) break;  // flat: a ridge or the image's border
      for (int c = 0; c < Dim; ++c) y[c] -= phi * g[c] / g2;
      phi = voxelPhi(y);
    }
    if (Kokkos::Experimental::fabs(phi) > 0.01 * h) return phi0;  // no surface reached
    double d2 = 0.0;
    for (int c = 0; c < Dim; ++c) d2 += (x[c] - y[c]) * (x[c] - y[c]);
    return phi0 < 0.0 ? -Math::sqrt(d2) : Math::sqrt(d2);
  }

  /// Signed distance to one solid (> 0 outside) and the unit normal out of it.
  KOKKOS_INLINE_FUNCTION double distance(const Solid& s, const double (&x)[Dim], double (&n)[Dim]) const {
    if (s.type == Solid::Voxels) return voxelDistance(x, n);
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
    if ((s.type == Solid::Cylinder || s.type == Solid::Tube) && Dim == 3) {  // remove the axial part
      double ra = 0.0;
      for (int c = 0; c < Dim; ++c) ra += r[c] * s.b[c];
      for (int c = 0; c < Dim; ++c) r[c] -= ra * s.b[c];
    }
    double rn = 0.0;
    for (int c = 0; c < Dim; ++c) rn += r[c] * r[c];
    rn = Math::sqrt(rn);
    for (int c = 0; c < Dim; ++c) n[c] = rn > 0.0 ? r[c] / rn : (c == 0 ? 1.0 : 0.0);
    if (s.type == Solid::Tube) {  // the fluid inside: the normal points to the axis
      for (int c = 0; c < Dim; ++c) n[c] = -n[c];
      return s.radius - rn;
    }
    return rn - s.radius;
  }

  Box<Dim> box_;
  Kokkos::View<Solid*, MemSpace> solids_;
  int n_ = 0;
  bool binned_ = false;
  int cells_[Dim] = {};
  Kokkos::View<const int*, MemSpace> always_, bin_offsets_, bin_members_;
  VoxelField voxels_;
};

}  // namespace Isph
