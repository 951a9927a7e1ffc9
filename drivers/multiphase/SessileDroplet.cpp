// SPDX-License-Identifier: BSD-3-Clause
// Scene sessile_droplet_2d: a droplet (the second fluid) resting on the floor of a box periodic
// along x, released as a half disc (90 degrees) and relaxing to the contact angle the wall
// prescribes (walls.contact_angle, through the droplet). Without gravity the equilibrium is a
// circular cap of the droplet's area: the angle measured from a circle fitted to the interface
// against the prescribed one, the cap's radius against sqrt(A / (theta - sin theta cos theta)).
#include "../FlowScene.hpp"
#include "../pieces/WalledBox.hpp"
#include "MultiphaseDeck.hpp"
#include <kernels/DropletSums.hpp>
#include <kernels/FieldCopy.hpp>
#include <src/StepChecks.hpp>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace Isph {

namespace {

/// Points on the interface: midpoints of the pairs (droplet, other fluid) closer than 1.5 dx,
/// from every rank's fluid particles (report time only).
std::vector<std::array<double, 2>> interfacePoints(MPI_Comm comm, const Particles<2>& P, int n_fluid, double dx, double length) {
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
  auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.colour);
  std::vector<double> mine;
  for (int i = 0; i < n_fluid; ++i) mine.insert(mine.end(), {x(i, 0), x(i, 1), c(i)});
  int ranks = 1, count = static_cast<int>(mine.size());
  MPI_Comm_size(comm, &ranks);
  std::vector<int> counts(ranks), offsets(ranks, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(offsets.back() + counts.back());
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
  const std::size_t n = all.size() / 3;
  // bin the other fluid's particles in cells of 1.5 dx (periodic along x)
  const double cell = 1.5 * dx;
  const int nx = std::max(1, static_cast<int>(length / cell));
  std::vector<std::vector<std::size_t>> bins;
  auto key = [&](double px, double py, int& bx, int& by) {
    bx = static_cast<int>(std::floor((px - length * std::floor(px / length)) / (length / nx))) % nx;
    by = static_cast<int>(std::floor(py / cell));
  };
  int by_max = 0;
  for (std::size_t k = 0; k < n; ++k) by_max = std::max(by_max, static_cast<int>(std::floor(all[3 * k + 1] / cell)) + 2);
  bins.resize(static_cast<std::size_t>(nx) * (by_max + 1));
  for (std::size_t k = 0; k < n; ++k) {
    if (all[3 * k + 2] >= 0.5) continue;
    int bx, by;
    key(all[3 * k], all[3 * k + 1], bx, by);
    if (by >= 0 && by <= by_max) bins[static_cast<std::size_t>(by) * nx + bx].push_back(k);
  }
  std::vector<std::array<double, 2>> points;
  for (std::size_t k = 0; k < n; ++k) {
    if (all[3 * k + 2] < 0.5) continue;
    int bx, by;
    key(all[3 * k], all[3 * k + 1], bx, by);
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        const int cy = by + oy, cx = ((bx + ox) % nx + nx) % nx;
        if (cy < 0 || cy > by_max) continue;
        for (std::size_t j : bins[static_cast<std::size_t>(cy) * nx + cx]) {
          double rx = all[3 * j] - all[3 * k];
          rx -= length * std::round(rx / length);
          const double ry = all[3 * j + 1] - all[3 * k + 1];
          if (rx * rx + ry * ry < cell * cell) points.push_back({all[3 * k] + 0.5 * rx, all[3 * k + 1] + 0.5 * ry});
        }
      }
  }
  return points;
}

/// The least-squares circle x^2 + y^2 + D x + E y + F = 0 (Kasa) through points, unwrapped
/// around `x0` along the periodic x: centre and radius; false if it is degenerate.
bool fitCircle(const std::vector<std::array<double, 2>>& points, double x0, double length, double& cx, double& cy, double& radius) {
  double A[3][3] = {}, b[3] = {};
  for (const auto& q : points) {
    const double px = q[0] - length * std::round((q[0] - x0) / length), py = q[1];
    const double row[3] = {px, py, 1.0}, rhs = -(px * px + py * py);
    for (int a = 0; a < 3; ++a) {
      b[a] += row[a] * rhs;
      for (int c = 0; c < 3; ++c) A[a][c] += row[a] * row[c];
    }
  }
  // Cramer's rule on the 3 x 3 normal equations
  auto det = [](const double(&m)[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(A);
  if (points.size() < 3 || !(std::abs(d) > 0.0)) return false;
  double s[3];
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) m[a][c] = c == k ? b[a] : A[a][c];
    s[k] = det(m) / d;
  }
  cx = -0.5 * s[0];
  cy = -0.5 * s[1];
  const double r2 = cx * cx + cy * cy - s[2];
  if (!(r2 > 0.0)) return false;
  radius = std::sqrt(r2);
  return true;
}

class SessileDroplet : public CaseReference<2> {
public:
  /// radius: the half disc whose area the droplet has; start: the angle of the cap it starts as.
  SessileDroplet(double length, double radius, double theta, double start, double dx, double support)
      : length_(length), radius_(radius), theta_(theta), start_(start), dx_(dx), support_(support) {}
  std::string describe() const override {
    return "the equilibrium of a droplet on a wall without gravity: a circular cap meeting the wall at the prescribed contact angle (through the droplet)";
  }
  void initialize(Particles<2>& P) const override {
    P.enableColour();
    const double r = capRadius(start_), c[2] = {0.5 * length_, -r * std::cos(start_)};
    dropletColour(ExecSpace(), P.n_owned, c, r, ConstPointView<2, MemSpace>(P.x), P.colour);
  }
  void report(YamlNode& e, MPI_Comm comm, const Particles<2>& P, double) const override {
    const int n_fluid = fluidCount(P);
    auto points = interfacePoints(comm, P, n_fluid, dx_, length_);
    // the fit leaves out the band next to the wall, where the wall condition shapes the normals
    std::vector<std::array<double, 2>> cap;
    for (const auto& q : points)
      if (q[1] > support_) cap.push_back(q);
    YamlNode& a = e["contact_angle"];
    const double expected_radius = capRadius(theta_);
    a["prescribed_degrees"] = theta_ * 180.0 / M_PI;
    a["interface_points"] = static_cast<double>(cap.size());
    double cx = 0.0, cy = 0.0, r = 0.0;
    if (!fitCircle(cap, 0.5 * length_, length_, cx, cy, r)) {
      a["note"] = "no circle fits the interface points";
      return;
    }
    const double cos_theta = std::max(-1.0, std::min(1.0, -cy / r));  // the wall at y = 0
    const double measured = std::acos(cos_theta);
    double misfit = 0.0;
    for (const auto& q : cap) {
      const double px = q[0] - length_ * std::round((q[0] - cx) / length_);
      misfit = std::max(misfit, std::abs(std::hypot(px - cx, q[1] - cy) - r));
    }
    a["measured_degrees"] = measured * 180.0 / M_PI;
    a["error_degrees"] = (measured - theta_) * 180.0 / M_PI;
    a["cap_radius"] = r;
    a["cap_radius_expected"] = expected_radius;
    a["cap_radius_relative_error"] = (r - expected_radius) / expected_radius;
    a["centre"]["x"] = cx;
    a["centre"]["y"] = cy;
    a["fit_max_deviation_over_dx"] = misfit / dx_;
    const double u_max = maxSpeed(comm, P.n_owned, P.u);
    e["max_speed"] = u_max;
  }

private:
  /// The radius of the cap of angle a with the half disc's area pi R^2 / 2.
  double capRadius(double a) const { return radius_ * std::sqrt(0.5 * M_PI / (a - std::sin(a) * std::cos(a))); }
  static int fluidCount(const Particles<2>& P) { return countFluid(ExecSpace(), P.n_owned, P.kind); }
  double length_, radius_, theta_, start_, dx_, support_;
};

}  // namespace

std::unique_ptr<Scene> makeSessileDropletScene() {
  FlowSceneSpec<2> spec{"sessile_droplet_2d", "2D droplet on a wall relaxing to its contact angle: the angle of the circle fitted to its interface",
                        Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) {
    flowParameters(p, 0.2, 1.5, 64, "particles per unit length (the box is domain.length x domain.height)");
    wallParameters(p);
    p.sublist("domain").set("length", 1.5, "length of the box along x (periodic)");
    p.sublist("domain").set("height", 0.625, "height of the box: the floor at y = 0, a lid at y = height");
    p.sublist("droplet").set("radius", 0.25, "the droplet's area is the half disc's of radius R, pi R^2 / 2");
    p.sublist("droplet").set("initial_angle", 90.0, "the droplet starts as the circular cap of this angle in degrees (0 < angle < 180; 90: the half disc)");
    p.sublist("walls").set("contact_angle", 60.0, "contact angle at the walls in degrees, through the droplet (0 < angle < 180; 90: neutral)");
    multiphaseParameters(p, 1.0, 0.2, 1.0);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const double Lx = d.sublist("domain").get<double>("length"), H = d.sublist("domain").get<double>("height");
    const double R = d.sublist("droplet").get<double>("radius"), angle = d.sublist("walls").get<double>("contact_angle");
    const double start = d.sublist("droplet").get<double>("initial_angle");
    require(std::isfinite(start) && start > 0.0 && start < 180.0, "droplet.initial_angle must be in (0, 180) degrees, got " + std::to_string(start));
    require(std::isfinite(angle) && angle > 0.0 && angle < 180.0, "walls.contact_angle must be in (0, 180) degrees, got " + std::to_string(angle));
    require(std::isfinite(Lx) && Lx > 0.0 && std::isfinite(H) && H > 0.0, "domain.length and domain.height must be > 0");
    const double dx = 1.0 / s.resolution, support = 2.0 * s.h_over_dx * dx, theta = angle * M_PI / 180.0;
    // the caps it starts as and relaxes to must fit: their bases inside the box, their tops below the lid
    for (const double a : {theta, start * M_PI / 180.0}) {
      const double cap_r = R * std::sqrt(0.5 * M_PI / (a - std::sin(a) * std::cos(a)));
      const double base = 2.0 * cap_r * (a < 0.5 * M_PI ? std::sin(a) : 1.0), top = cap_r * (1.0 - std::cos(a));
      require(std::isfinite(R) && R > 2.0 * support && base < Lx - 2.0 * support && top < H - 2.0 * support,
              "droplet.radius must leave the caps it starts as and relaxes to (at " + std::to_string(a * 180.0 / M_PI) + " degrees: base " +
                  std::to_string(base) + ", height " + std::to_string(top) + ") two kernel supports from the box's ends and lid, and be over two supports (" +
                  std::to_string(2.0 * support) + "), got " + std::to_string(R));
    }
    const double extent[2] = {Lx, H};
    const bool walled[2] = {false, true};
    auto box = std::make_unique<WalledBox<2>>(s, dx, extent, walled, R);
    box->add(plane(2, 1, 0.0, 1));
    box->add(plane(2, 1, H, -1));
    FlowCase<2> c;
    c.multiphase = readMultiphase(s, d, dx);
    MultiphaseSettings& m = *c.multiphase;
    require(m.sigma > 0.0, "multiphase.surface_tension.coefficient must be > 0: the contact angle is a balance of surface tensions");
    m.contact_angle = theta;
    // the capillary velocity scale sqrt(sigma / (rho R)) bounds the energy
    c.speed = std::sqrt(m.sigma / (m.fluids.density[1] * R));
    c.reynolds = c.speed * 2.0 * R / s.viscosity;
    c.energy = EnergyKind::Driven;
    c.reference = box->addDeckSolids(d, std::make_unique<SessileDroplet>(Lx, R, theta, start * M_PI / 180.0, dx, support));
    c.geometry = std::move(box);
    return c;
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
