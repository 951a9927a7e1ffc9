// SPDX-License-Identifier: BSD-3-Clause
// Scene rising_bubble_2d: Hysing et al.'s test case 1 (Int. J. Numer. Meth. Fluids 60, 2009): a
// bubble (the second fluid, R = 0.25 at (0.5, 0.5)) rising under gravity in [0, 1] x [0, 2],
// no-slip floor and lid, free-slip side walls; rho 1000 / 100, mu 10 / 1, g = 0.98, sigma = 24.5
// (Re 35, Eo 10). Against their benchmark quantities: the smallest circularity and its time, the
// largest rise velocity and its time, the centroid's height at t = 3 (docs/REFERENCES.md §7).
#include "../FlowScene.hpp"
#include "../pieces/WalledBox.hpp"
#include "MultiphaseDeck.hpp"
#include <kernels/DropletSums.hpp>
#include <cmath>
#include <memory>
#include <string>

namespace Isph {

namespace {

/// Hysing et al. 2009, test case 1, the finest level of each of the three codes (TP2D, FreeLIFE,
/// MooNMD): {TP2D, FreeLIFE, MooNMD}.
struct HysingCase1 {
  static constexpr double circularity_min[3] = {0.9013, 0.9011, 0.9013};
  static constexpr double time_of_circularity_min[3] = {1.9000, 1.8750, 1.9041};
  static constexpr double rise_velocity_max[3] = {0.2417, 0.2421, 0.2417};
  static constexpr double time_of_rise_velocity_max[3] = {0.9213, 0.9313, 0.9239};
  static constexpr double centroid_y_at_3[3] = {1.0813, 1.0799, 1.0817};
};

class HysingBubble : public CaseReference<2> {
public:
  /// `hysing`: the deck is their case 1 (else the run is only measured, not compared).
  HysingBubble(double radius, double x0, double y0, std::shared_ptr<const SecondFluidHistory> history, bool hysing)
      : radius_(radius), centre_{x0, y0}, history_(std::move(history)), hysing_(hysing) {}
  std::string describe() const override {
    return "Hysing et al. (2009) test case 1: circularity minimum, rise velocity maximum (and their times), centroid height at t = 3; TP2D's values, the other "
           "two codes' beside them";
  }
  void initialize(Particles<2>& P) const override {
    P.enableColour();
    dropletColour(ExecSpace(), P.n_owned, centre_, radius_, ConstPointView<2, MemSpace>(P.x), P.colour);
  }
  void report(YamlNode& e, MPI_Comm, const Particles<2>&, double t) const override {
    const SecondFluidHistory& h = *history_;
    YamlNode& r = e["hysing"];
    if (!hysing_) {
      r["note"] = "not compared: the column, bubble, fluids or sigma differ from Hysing et al.'s test case 1 (multiphase.second_fluid has the measurements)";
      return;
    }
    r["reference"] = "Hysing et al., Int. J. Numer. Meth. Fluids 60 (2009) 1259, test case 1 (TP2D; FreeLIFE and MooNMD as the spread)";
    if (t < 3.0 - 1e-6) r["note"] = "the run ends at t = " + std::to_string(t) + ", before Hysing's t = 3: the extremes below are over [0, t] only";
    compare(r["circularity_min"], h.circularity_min, HysingCase1::circularity_min);
    compare(r["time_of_circularity_min"], h.t_circularity_min, HysingCase1::time_of_circularity_min);
    compare(r["rise_velocity_max"], h.rise_max, HysingCase1::rise_velocity_max);
    compare(r["time_of_rise_velocity_max"], h.t_rise_max, HysingCase1::time_of_rise_velocity_max);
    if (std::abs(t - 3.0) < 1e-6) {
      compare(r["centroid_y_at_3"], h.last.centroid[1], HysingCase1::centroid_y_at_3);
    } else {
      r["centroid_y_at_3"]["note"] = "not compared: the run ends at t = " + std::to_string(t) + ", Hysing's value is at t = 3";
    }
  }

private:
  static void compare(YamlNode& n, double measured, const double (&ref)[3]) {
    n["measured"] = measured;
    n["expected"] = ref[0];
    n["relative_error"] = (measured - ref[0]) / ref[0];
    n["others"]["freelife"] = ref[1];
    n["others"]["moonmd"] = ref[2];
  }
  double radius_;
  double centre_[2];
  std::shared_ptr<const SecondFluidHistory> history_;
  bool hysing_;
};

}  // namespace

std::unique_ptr<Scene> makeRisingBubbleScene() {
  FlowSceneSpec<2> spec{"rising_bubble_2d", "2D bubble rising in a walled column, Hysing et al. (2009) test case 1: circularity, rise velocity, centroid",
                        Boundaries::Walled};
  spec.keys = [](Teuchos::ParameterList& p) {
    flowParameters(p, 0.01, 3.0, 40, "particles across the column's width (its height is twice that)");
    wallParameters(p);
    p.sublist("fluid").set("density", 1000.0, "density of the column's fluid (the first)");
    p.sublist("column").set("width", 1.0, "width of the column [0, width] x [0, 2 width]");
    p.sublist("bubble").set("radius", 0.25, "bubble radius R, its centre at (width / 2, width / 2) (between a kernel support and width / 2 less one)");
    p.sublist("shifting").set("coefficient", 0.02, "Xu et al. particle shifting coefficient C (0: off; along the interface only near it)");
    multiphaseParameters(p, 100.0, 0.01, 24.5, 0.98);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& d, MPI_Comm) {
    const double W = d.sublist("column").get<double>("width"), R = d.sublist("bubble").get<double>("radius");
    require(std::isfinite(W) && W > 0.0, "column.width must be > 0, got " + std::to_string(W));
    const double dx = W / s.resolution, support = 2.0 * s.h_over_dx * dx;
    require(std::isfinite(R) && R > support && R < 0.5 * W - support, "bubble.radius must be between a kernel support (" + std::to_string(support) +
                                                                          ") and column.width / 2 less one (" + std::to_string(0.5 * W - support) + "), got " +
                                                                          std::to_string(R));
    auto box = walledColumn(s, W, dx);
    FlowCase<2> c;
    c.multiphase = readMultiphase(s, d, dx);
    const MultiphaseSettings& m = *c.multiphase;
    require(m.gravity > 0.0 || m.sigma > 0.0, "multiphase.gravity and multiphase.surface_tension.coefficient are both 0: nothing moves the bubble or holds it");
    // Hysing's velocity scale U_g = sqrt(2 g R); without gravity (a bubble at rest) the capillary sqrt(sigma / (rho2 R))
    c.speed = m.gravity > 0.0 ? std::sqrt(m.gravity * 2.0 * R) : std::sqrt(m.sigma / (m.fluids.density[1] * R));
    c.reynolds = m.fluids.density[0] * c.speed * 2.0 * R / m.fluids.viscosity[0];
    c.energy = EnergyKind::Driven;
    // Hysing's values hold for their case only: the column, the bubble, the fluids and sigma as the deck's defaults
    auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); };
    const bool hysing = same(W, 1.0) && same(R, 0.25) && same(m.fluids.density[0], 1000.0) && same(m.fluids.density[1], 100.0) &&
                        same(m.fluids.viscosity[0], 10.0) && same(m.fluids.viscosity[1], 1.0) && same(m.gravity, 0.98) && same(m.sigma, 24.5);
    std::unique_ptr<CaseReference<2>> reference = std::make_unique<HysingBubble>(R, 0.5 * W, 0.5 * W, m.history, hysing);
    c.reference = box->addDeckSolids(d, std::move(reference));
    c.geometry = std::move(box);
    return c;
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
