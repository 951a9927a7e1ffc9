// SPDX-License-Identifier: BSD-3-Clause
// Walled validation scenes (REFERENCES.md sections 3-5): poiseuille_2d, couette_2d, slip_channel_2d,
// cavity_2d, cylinder_array_2d, duct_3d. Wall particles in layers one kernel support thick, Morris
// mirroring in the velocity rows, homogeneous Neumann pressure; each run reports its error against
// its reference (series solution, Ghia et al., Sangani & Acrivos).
#include "FlowRun.hpp"
#include "SolidsDeck.hpp"
#include <kernels/WendlandC2.hpp>
#include <kernels/WendlandC4.hpp>
#include <src/ChannelFlows.hpp>
#include <src/WalledLattice.hpp>

namespace Isph {

namespace {

using namespace FlowRun;

/// Ghia, Ghia & Shin (1982), u on the vertical centreline x = 0.5, interior points (y, u).
/// Re = 100 from REFERENCES.md; Re = 400 and 1000 from the same table as widely reproduced
/// (secondary copies; not in REFERENCES.md).
struct GhiaTable {
  int reynolds;
  double y[15], u[15];
};
const GhiaTable ghia_tables[] = {
    {100,
     {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547},
     {0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090, -0.15662, -0.10150, -0.06434, -0.04775, -0.04192, -0.03717}},
    {400,
     {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547},
     {0.75837, 0.68439, 0.61756, 0.55892, 0.29093, 0.16256, 0.02135, -0.11477, -0.17119, -0.32726, -0.24299, -0.14612, -0.10338, -0.09266, -0.08186}},
    {1000,
     {0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547},
     {0.65928, 0.57492, 0.51117, 0.46604, 0.33304, 0.18719, 0.05702, -0.06080, -0.10648, -0.27805, -0.38289, -0.29730, -0.22220, -0.20196, -0.18109}},
};

/// Sangani & Acrivos (1982), Table 1 (secondary): F / (mu U) of a square array of cylinders.
const double sangani_c[] = {0.05, 0.10, 0.20, 0.30, 0.40, 0.50};
const double sangani_drag[] = {15.56, 24.83, 51.53, 102.9, 217.9, 532.6};

/// No exact field (cavity, cylinder array): zero everywhere, the initial state.
template <int Dim> struct AtRest {
  static constexpr int dim = Dim;
  KOKKOS_INLINE_FUNCTION void velocity(const double (&)[Dim], double, double (&u)[Dim]) const {
    for (int d = 0; d < Dim; ++d) u[d] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION double pressure(const double (&)[Dim], double) const { return 0.0; }
};

enum class Extra { None, Ghia, Drag };

/// What a walled scene is: its box and solids, the lattice, the fluid at rest at t = 0, the
/// body force, and its reference: an exact field (`Reference`, sampled at several times when
/// transient), the Ghia table, or the Sangani-Acrivos drag.
template <int Dim, class Reference> class WalledCase {
public:
  static constexpr int dim = Dim;
  struct Setup {
    Box<Dim> box, fluid_box;  ///< the lattice's box (fluid box plus wall layers along walled directions)
    Kokkos::Array<int, Dim> sites;
    double dx = 0.0, thickness = 0.0, length = 1.0, speed = 1.0, reynolds = 0.0, viscosity = 1.0;
    double body_force[3] = {0.0, 0.0, 0.0};
    std::vector<Solid> solids;
    Reference reference;
    bool has_field = false, transient = false, custom = false;
    std::string reference_text;
    Extra extra = Extra::None;
    int ghia_reynolds = 0;
    double solid_fraction = 0.0, time_end = 1.0;
  };
  explicit WalledCase(Setup s) : s_(std::move(s)) {}

  double length() const { return s_.length; }
  double spacing() const { return s_.dx; }
  Box<Dim> box() const { return s_.box; }
  Particles<Dim> particles(MPI_Comm comm) {
    const Geometry<Dim> geometry(s_.solids, s_.box, s_.thickness);
    Particles<Dim> P = makeWalledParticles<Dim>(comm, s_.box, s_.fluid_box, s_.sites, s_.dx, s_.thickness, geometry, counts_);
    require(counts_.fluid > 0, "the solids leave no fluid particle in the domain");
    return P;
  }
  void initialize(Particles<Dim>&) const {}  // at rest; the walls carry their velocity
  void configure(ProjectionSettings& ps) const {
    for (int d = 0; d < 3; ++d) ps.body_force[d] = s_.body_force[d];
  }
  FlowErrors errors(MPI_Comm comm, const Particles<Dim>& P, double t) const {
    if (!s_.has_field) {
      const double nan = std::nan("");
      return {nan, nan, nan, nan, 0.0};
    }
    return flowErrors(comm, P, s_.reference, s_.transient ? t : 1e30);
  }
  double speed() const { return s_.speed; }
  double reynolds() const { return s_.reynolds; }
  const std::string& reference() const { return s_.reference_text; }
  bool decaying() const { return false; }
  double energyScale(double ke_initial) const { return std::max(ke_initial, 0.5 * s_.speed * s_.speed); }
  std::string energyScaleName() const { return "U^2/2 (U the scene's velocity scale)"; }

  /// Transient references: the error at t_end / 2^k, k = 5 ... 0 (from the start to steady state).
  void observe(MPI_Comm comm, const Particles<Dim>& P, double t) {
    if (!s_.has_field || !s_.transient) return;
    while (next_sample_ <= 5) {
      const double ts = s_.time_end / std::pow(2.0, 5 - next_sample_);
      if (t < ts * (1.0 - 1e-9)) break;
      history_.emplace_back(t, errors(comm, P, t).velocity_rms_relative);
      ++next_sample_;
    }
  }

  void report(YamlNode& e, MPI_Comm comm, const Particles<Dim>& P, double) const {
    e["fluid_sites"] = counts_.fluid;
    e["wall_sites"] = counts_.wall;
    if (s_.custom) e["note"] = "the deck adds solids: the scene's reference does not apply";
    for (std::size_t k = 0; k < history_.size(); ++k) {
      YamlNode& h = e["history"][std::to_string(k)];
      h["t"] = history_[k].first;
      h["velocity_rms_relative"] = history_[k].second;
    }
    if (!history_.empty()) {
      double worst = 0.0;
      for (const auto& h : history_) worst = std::max(worst, h.second);
      e["history_max_velocity_rms_relative"] = worst;
    }
    if (s_.extra == Extra::Ghia) ghiaReport(e, comm, P);
    if (s_.extra == Extra::Drag) dragReport(e, comm, P);
  }

private:
  /// u_x on x = 0.5 at Ghia's points: corrected-kernel (Shepard) interpolation of the fluid particles.
  void ghiaReport(YamlNode& e, MPI_Comm comm, const Particles<Dim>& P) const {
    const GhiaTable* table = nullptr;
    for (const auto& t : ghia_tables)
      if (t.reynolds == s_.ghia_reynolds) table = &t;
    YamlNode& g = e["ghia"];
    if (!table) {
      g["note"] = "no Ghia et al. table for this Reynolds number (100, 400, 1000)";
      return;
    }
    const WendlandC2<Dim> w(1.5 * s_.dx);
    double sums[30] = {};
    for (int k = 0; k < 15; ++k) {
      const double py = table->y[k] * s_.length;
      const double px = 0.5 * s_.length;
      const auto x = P.x, u = P.u;
      const auto V = P.volume;
      const auto kind = P.kind;
      double num = 0.0, den = 0.0;
      Kokkos::parallel_reduce("Isph::Cavity::probe", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) != 0) return;
        const double r = Math::sqrt((x(i, 0) - px) * (x(i, 0) - px) + (x(i, 1) - py) * (x(i, 1) - py));
        a += w.value(r) * V(i) * u(i, 0);
      }, num);
      Kokkos::parallel_reduce("Isph::Cavity::probeWeight", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, double& a) {
        if (kind(i) != 0) return;
        const double r = Math::sqrt((x(i, 0) - px) * (x(i, 0) - px) + (x(i, 1) - py) * (x(i, 1) - py));
        a += w.value(r) * V(i);
      }, den);
      sums[2 * k] = num;
      sums[2 * k + 1] = den;
    }
    MPI_Allreduce(MPI_IN_PLACE, sums, 30, MPI_DOUBLE, MPI_SUM, comm);
    double worst = 0.0;
    for (int k = 0; k < 15; ++k) {
      const double u = sums[2 * k] / sums[2 * k + 1] / s_.speed;
      YamlNode& pt = g["points"][std::to_string(k)];
      pt["y"] = table->y[k];
      pt["u"] = u;
      pt["u_ghia"] = table->u[k];
      worst = std::max(worst, std::abs(u - table->u[k]));
    }
    g["reynolds"] = table->reynolds;
    g["max_abs_deviation"] = worst;
    g["definition"] = "max over Ghia's 15 interior points on x = 0.5 of |u/U - u_Ghia|, u from a kernel-weighted (Shepard) average of the fluid particles";
  }

  /// F / (mu U): the body force on the fluid balances the drag at steady state; with a mean
  /// pressure gradient G = rho g driving the same flow, the force per cylinder is G L^2 (Sangani
  /// and Acrivos' F), and U is the superficial velocity (1/L^2) sum_fluid V u_x.
  void dragReport(YamlNode& e, MPI_Comm comm, const Particles<Dim>& P) const {
    const auto u = P.u;
    const auto V = P.volume;
    const auto kind = P.kind;
    double sums[2] = {0.0, 0.0};
    Kokkos::parallel_reduce("Isph::Cylinders::flux", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, double& a) {
      if (kind(i) == 0) a += V(i) * u(i, 0);
    }, sums[0]);
    Kokkos::parallel_reduce("Isph::Cylinders::fluidVolume", Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i, double& a) {
      if (kind(i) == 0) a += V(i);
    }, sums[1]);
    MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, comm);
    // superficial velocity: the fluid's mean velocity times the porosity 1 - c (the particles'
    // volumes sum to the fluid area only up to the lattice's staircase of the cylinder)
    const double area = s_.length * s_.length, U = sums[0] / sums[1] * (1.0 - s_.solid_fraction);
    const double drag = s_.body_force[0] * area / (s_.viscosity * U);
    YamlNode& d = e["drag"];
    d["solid_fraction"] = s_.solid_fraction;
    d["superficial_velocity"] = U;
    d["particle_fluid_area_over_exact"] = sums[1] / (area * (1.0 - s_.solid_fraction));
    d["F_over_mu_U"] = drag;
    double ref = std::nan("");
    for (int k = 0; k < 6; ++k)
      if (std::abs(sangani_c[k] - s_.solid_fraction) < 1e-9) ref = sangani_drag[k];
    d["sangani_acrivos"] = ref;
    d["relative_error"] = std::isnan(ref) ? ref : (drag - ref) / ref;
    d["definition"] = "F/(mu U) = g L^2 / (nu U), U = sum over fluid of V u_x / L^2 (superficial); Sangani & Acrivos Table 1 at c = 0.05, 0.1, 0.2, 0.3, 0.4, 0.5";
  }

  Setup s_;
  WalledCounts counts_;
  int next_sample_ = 0;
  std::vector<std::pair<double, double>> history_;
};

Solid plane(int dim, int axis, double at, int side, const double (&velocity)[3] = {0, 0, 0}, double slip = -1.0) {
  Solid s;
  s.type = Solid::Plane;
  s.a[axis] = at;
  s.b[axis] = side;  // normal into the fluid
  for (int d = 0; d < dim; ++d) s.velocity[d] = velocity[d];
  s.slip = slip;
  return s;
}

class WallScene : public Scene {
public:
  WallScene(std::string name, int dim, std::string description) : name_(std::move(name)), dim_(dim), description_(std::move(description)) {}
  std::string description() const override { return description_; }
  std::vector<std::string> freeSublists() const override { return {"Belos", "MueLu", "solids"}; }
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList p("isph");
    p.set("scene", name_, "scene name");
    const bool cavity = name_ == "cavity_2d", cylinders = name_ == "cylinder_array_2d", duct = name_ == "duct_3d";
    const char* across = cavity ? "particles along the cavity side" : cylinders ? "particles along the array cell's side" : "particles across the channel width";
    commonParameters(p, 1.0, cavity ? 30.0 : cylinders ? 0.3 : name_ == "slip_channel_2d" ? 1.5 : duct ? 0.5 : 1.0, cavity ? 64 : duct ? 16 : 40, across);
    Teuchos::ParameterList& walls = p.sublist("walls");
    walls.set("distance", std::string("normals"), "a fluid particle's wall distance: normals (from the wall particles' surface points) or holmes (one-sided kernel sum)");
    walls.set("min_distance", 0.25, "lower bound of a fluid particle's wall distance in the mirror, in spacings");
    walls.set("robin", std::string("mirror"), "slip (Robin) walls: mirror (the Robin profile through each pair) or boundary_force (Pan et al.: Neumann mirror plus a volumetric force)");
    p.sublist("solids", false, "extra solids (obstacles), each a map: type plane|box|circle|cylinder|sphere|spheres_file, its keys, velocity, slip");
    if (cavity) {
      p.sublist("fluid").remove("viscosity");  // nu = U L / Re
      p.set("reynolds", 100.0, "Reynolds number U L / nu (Ghia et al. tables at 100, 400, 1000)");
      p.sublist("cavity").set("side", 1.0, "side L of the square cavity");
      p.sublist("flow").set("lid_velocity", 1.0, "velocity U of the lid (the wall y = L)");
      p.sublist("shifting").set("coefficient", 0.02, "Xu et al. particle shifting coefficient C (0: off)");
    } else if (cylinders) {
      p.sublist("cell").set("side", 1.0, "side L of the periodic array cell");
      p.sublist("cylinder").set("solid_fraction", 0.1, "pi a^2 / L^2 (Sangani & Acrivos: 0.05, 0.1, 0.2, 0.3, 0.4, 0.5)");
      p.sublist("flow").set("body_force", 1.0, "acceleration g along x driving the flow (Stokes flow: keep g L^3 / nu^2 small)");
      p.sublist("time").set("theta", 1.0, "backward Euler: the run marches to the steady Stokes flow");
      p.sublist("time").set("dt", 0.01, "time step");
    } else {
      Teuchos::ParameterList& c = p.sublist(duct ? "duct" : "channel");
      c.set("width", 1.0, duct ? "side W of the square duct's cross-section" : "distance H between the plates");
      c.set("length", 0.5, "periodic length along the flow, in widths (at least two kernel supports plus skin)");
      if (name_ == "couette_2d")
        p.sublist("flow").set("wall_velocity", 1.0, "velocity V0 of the upper plate (from t = 0)");
      else
        p.sublist("flow").set("body_force", 8.0, "acceleration F along the channel (u_max = F H^2 / (8 nu) between plates)");
      if (name_ == "slip_channel_2d") walls.set("slip", 10.0, "Robin coefficient beta of both plates, -du/dn = beta u (1/length; large: no-slip)");
    }
    return p;
  }

  int run(MPI_Comm comm, const Teuchos::ParameterList& deck, const RunOptions& options) override {
    FlowSettings s = checkedSettings(deck);
    checkSolverKeys(deck);
    require(s.theta != 0.0, "time.theta = 0 (explicit viscous term) is for periodic scenes; walls need theta in [0.5, 1]");
    const bool c4 = s.kernel == "wendland_c4";
    if (dim_ == 2) {
      if (name_ == "poiseuille_2d") return runCase<PoiseuilleStartup>(comm, s, deck, options, c4);
      if (name_ == "couette_2d") return runCase<CouetteStartup>(comm, s, deck, options, c4);
      if (name_ == "slip_channel_2d") return runCase<SlipPoiseuille>(comm, s, deck, options, c4);
      return runCase<AtRest<2>>(comm, s, deck, options, c4);
    }
    return runCase<DuctStartup>(comm, s, deck, options, c4);
  }

private:
  template <class Reference> int runCase(MPI_Comm comm, FlowSettings& s, const Teuchos::ParameterList& deck, const RunOptions& options, bool c4) {
    constexpr int Dim = Reference::dim;
    using Case = WalledCase<Dim, Reference>;
    typename Case::Setup st = setup<Dim, Reference>(s, deck);
    Case c(std::move(st));
    if (c4) return runFlow<Case, WendlandC4<Dim>>(comm, name_, s, deck, options, c);
    return runFlow<Case, WendlandC2<Dim>>(comm, name_, s, deck, options, c);
  }

  /// The scene's geometry and reference from its keys.
  template <int Dim, class Reference> typename WalledCase<Dim, Reference>::Setup setup(FlowSettings& s, const Teuchos::ParameterList& d) const {
    typename WalledCase<Dim, Reference>::Setup st;
    const int res = s.resolution;
    const double h = s.h_over_dx;  // in spacings
    const int layers = static_cast<int>(std::ceil(2.0 * h - 1e-9));  // one kernel support
    const double support_cells = 2.0 * h + s.skin;
    auto walled = [&](int axis) { st.box.periodic[axis] = st.fluid_box.periodic[axis] = false; };
    auto extent = [&](int axis, double length) {  // fluid [0, length]; walled directions get the layers outside
      const int n = static_cast<int>(std::lround(length / st.dx));
      require(std::abs(n * st.dx - length) < 1e-9 * length, "the domain length along direction " + std::to_string(axis) +
                                                                 " must be a whole number of spacings (" + std::to_string(length / st.dx) + ")");
      st.fluid_box.lo[axis] = 0.0;
      st.fluid_box.hi[axis] = length;
      const int extra = st.box.periodic[axis] ? 0 : layers;
      st.box.lo[axis] = -extra * st.dx;
      st.box.hi[axis] = length + extra * st.dx;
      st.sites[axis] = n + 2 * extra;
      if (st.box.periodic[axis])
        require(n >= 2.0 * support_cells, "the periodic length along direction " + std::to_string(axis) + " holds " + std::to_string(n) +
                                              " spacings: it needs at least two kernel supports plus skin (" + std::to_string(2.0 * support_cells) +
                                              "); raise the length or the resolution");
    };
    for (int a = 0; a < Dim; ++a) st.box.periodic[a] = st.fluid_box.periodic[a] = true;
    st.viscosity = s.viscosity;
    st.time_end = s.time_end;
    const std::string scene = name_;
    if (scene == "cavity_2d") {
      const double L = d.sublist("cavity").get<double>("side"), U = d.sublist("flow").get<double>("lid_velocity"), Re = d.get<double>("reynolds");
      require(L > 0.0 && std::isfinite(L), "cavity.side must be > 0");
      require(U > 0.0 && std::isfinite(U), "flow.lid_velocity must be > 0");
      require(Re > 0.0 && Re <= 1e5, "reynolds must be in (0, 1e5]");
      s.viscosity = st.viscosity = U * L / Re;
      st.dx = L / res;
      walled(0);
      walled(1);
      extent(0, L);
      extent(1, L);
      const double lid[3] = {U, 0.0, 0.0};
      st.solids = {plane(2, 0, 0.0, 1), plane(2, 0, L, -1), plane(2, 1, 0.0, 1), plane(2, 1, L, -1, lid)};  // side walls own the corners
      st.length = L;
      st.speed = U;
      st.reynolds = Re;
      st.extra = Extra::Ghia;
      st.ghia_reynolds = static_cast<int>(std::lround(Re));
      st.reference_text = "Ghia, Ghia & Shin (1982): u on the vertical centreline (error.ghia)";
    } else if (scene == "cylinder_array_2d") {
      const double L = d.sublist("cell").get<double>("side"), c = d.sublist("cylinder").get<double>("solid_fraction"), g = d.sublist("flow").get<double>("body_force");
      require(L > 0.0 && std::isfinite(L), "cell.side must be > 0");
      require(c > 0.0 && c < M_PI / 4.0, "cylinder.solid_fraction must be in (0, pi/4) (touching cylinders at pi/4)");
      require(g > 0.0 && std::isfinite(g), "flow.body_force must be > 0");
      st.dx = L / res;
      extent(0, L);
      extent(1, L);
      Solid cyl;
      cyl.type = Solid::Cylinder;
      cyl.a[0] = cyl.a[1] = 0.5 * L;
      cyl.radius = L * std::sqrt(c / M_PI);
      require(cyl.radius >= 2.0 * st.dx, "the cylinder radius is below two spacings: raise resolution");
      st.solids = {cyl};
      st.body_force[0] = g;
      st.length = L;
      st.solid_fraction = c;
      // Hasimoto's dilute estimate of the superficial velocity, the scale for time steps and checks
      st.speed = g * L * L / (4.0 * M_PI * s.viscosity) * std::max(0.05, std::log(1.0 / std::sqrt(c)) - 0.738 + c);
      st.reynolds = st.speed * L / s.viscosity;
      st.extra = Extra::Drag;
      st.reference_text = "Sangani & Acrivos (1982) Table 1: drag F/(mu U) of a square array (error.drag)";
    } else {  // channels and the duct
      const bool duct = scene == "duct_3d";
      const auto& c = d.sublist(duct ? "duct" : "channel");
      const double H = c.get<double>("width"), len = c.get<double>("length") * H;
      require(H > 0.0 && std::isfinite(H), std::string(duct ? "duct" : "channel") + ".width must be > 0");
      require(len > 0.0 && std::isfinite(len), std::string(duct ? "duct" : "channel") + ".length must be > 0");
      st.dx = H / res;
      const int flow_axis = duct ? 2 : 0;
      walled(1);
      if (duct) walled(0);
      for (int a = 0; a < Dim; ++a) extent(a, a == flow_axis ? len : H);
      double top_velocity[3] = {0.0, 0.0, 0.0};
      double slip = -1.0;
      if (scene == "couette_2d") {
        top_velocity[0] = d.sublist("flow").get<double>("wall_velocity");
        require(std::isfinite(top_velocity[0]) && top_velocity[0] != 0.0, "flow.wall_velocity must be nonzero");
      } else {
        st.body_force[flow_axis] = d.sublist("flow").get<double>("body_force");
        require(std::isfinite(st.body_force[flow_axis]) && st.body_force[flow_axis] > 0.0, "flow.body_force must be > 0");
      }
      if (scene == "slip_channel_2d") {
        slip = d.sublist("walls").get<double>("slip");
        require(slip > 0.0 && std::isfinite(slip), "walls.slip must be > 0 (1/length)");
      }
      st.solids = {plane(Dim, 1, 0.0, 1, {0, 0, 0}, slip), plane(Dim, 1, H, -1, top_velocity, slip)};
      if (duct) {
        st.solids.push_back(plane(Dim, 0, 0.0, 1));
        st.solids.push_back(plane(Dim, 0, H, -1));
      }
      st.length = H;
      st.has_field = true;
      const double F = st.body_force[flow_axis], nu = s.viscosity;
      if constexpr (std::is_same<Reference, PoiseuilleStartup>::value) {
        st.reference = {F, nu, H};
        st.transient = true;
        st.reference_text = "start-up Poiseuille series (REFERENCES.md section 4); error.history at t_end / 2^k";
      } else if constexpr (std::is_same<Reference, CouetteStartup>::value) {
        st.reference = {top_velocity[0], nu, H};
        st.transient = true;
        st.reference_text = "start-up Couette series (REFERENCES.md section 4); error.history at t_end / 2^k";
      } else if constexpr (std::is_same<Reference, SlipPoiseuille>::value) {
        st.reference = {F, nu, H, slip};
        st.reference_text = "steady slip Poiseuille u = F/(2 nu) [y (H - y) + H/beta] (the run must reach steady state)";
      } else if constexpr (std::is_same<Reference, DuctStartup>::value) {
        st.reference = {F, nu, H, H};
        st.transient = true;
        st.reference_text = "start-up square-duct double series; error.history at t_end / 2^k";
      }
      if constexpr (!std::is_same<Reference, AtRest<Dim>>::value) st.speed = st.reference.speed();
      st.reynolds = st.speed * H / nu;
    }
    st.thickness = layers * st.dx;
    // extra solids from the deck: obstacles; the scene's reference then no longer applies
    const auto extra = parseSolids(d.sublist("solids"), Dim);
    if (!extra.empty()) {
      st.custom = true;
      st.has_field = false;
      st.extra = Extra::None;
      st.reference_text = "none: the deck adds solids";
      st.solids.insert(st.solids.end(), extra.begin(), extra.end());
    }
    return st;
  }

  std::string name_;
  int dim_;
  std::string description_;
};

} // namespace

std::unique_ptr<Scene> makePoiseuilleScene() {
  return std::make_unique<WallScene>("poiseuille_2d", 2, "2D Poiseuille start-up between no-slip plates (body force), against the series solution");
}
std::unique_ptr<Scene> makeCouetteScene() {
  return std::make_unique<WallScene>("couette_2d", 2, "2D Couette start-up (upper plate moved from t = 0), against the series solution");
}
std::unique_ptr<Scene> makeSlipChannelScene() {
  return std::make_unique<WallScene>("slip_channel_2d", 2, "2D channel with partial-slip (Robin) plates, against the steady slip-Poiseuille profile");
}
std::unique_ptr<Scene> makeCavityScene() {
  return std::make_unique<WallScene>("cavity_2d", 2, "2D lid-driven cavity, against Ghia et al. (1982) on the vertical centreline");
}
std::unique_ptr<Scene> makeCylinderArrayScene() {
  return std::make_unique<WallScene>("cylinder_array_2d", 2, "Stokes flow through a periodic square array of cylinders, drag against Sangani & Acrivos (1982)");
}
std::unique_ptr<Scene> makeDuctScene() {
  return std::make_unique<WallScene>("duct_3d", 3, "3D start-up flow in a square duct (periodic along z), against the double series solution");
}

} // namespace Isph
