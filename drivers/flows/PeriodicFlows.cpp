// SPDX-License-Identifier: BSD-3-Clause
// Scenes taylor_green_2d, abc_3d and bench_3d: periodic flows with exact solutions
// (references/AnalyticFlows.hpp) on a periodic lattice, started from the solution at t = 0.
#include "../FlowScene.hpp"
#include "../pieces/ExactReference.hpp"
#include "../pieces/PeriodicLattice.hpp"
#include <references/AnalyticFlows.hpp>

namespace Isph {

namespace {

/// A decaying periodic flow from its exact solution: the lattice, the field at t = 0, its error.
template <int Dim, class Field> FlowCase<Dim> periodicCase(const FlowSettings& s, const Teuchos::ParameterList& deck, const Field& field, const char* text) {
  FlowCase<Dim> c;
  auto lattice = std::make_unique<PeriodicLattice<Dim>>(s, deck);
  const double k = 2.0 * M_PI / lattice->length();
  c.geometry = std::move(lattice);
  c.reference = std::make_unique<ExactReference<Dim, Field>>(field, ExactUse{true, false, 0.0}, text);
  c.speed = field.speed();
  c.reynolds = field.speed() / (s.viscosity * k);
  c.energy = EnergyKind::Decaying;
  return c;
}

double amplitude(const Teuchos::ParameterList& deck) {
  const double a = deck.sublist("flow").get<double>("amplitude");
  require(std::isfinite(a) && a > 0.0, "flow.amplitude must be > 0");
  return a;
}
double wavenumber(const Teuchos::ParameterList& deck) {
  return 2.0 * M_PI / deck.sublist("domain").get<double>("length");
}

void periodicKeys(Teuchos::ParameterList& p, double viscosity, double time_end, int resolution, const char* amplitude_doc) {
  flowParameters(p, viscosity, time_end, resolution, "particles per side of the box [0, domain.length]^d");
  periodicLatticeKeys(p);
  p.sublist("flow").set("amplitude", 1.0, amplitude_doc);
}

/// The validation flows' particles are shifted by default: Lagrangian particles without shifting
/// cluster along the stagnation lines and fail Taylor-Green at Re 100 at steps 21-73 (README
/// "Default particle motion"). bench_3d keeps its definition (Lagrangian, no shifting).
void shiftingByDefault(Teuchos::ParameterList& p) {
  p.sublist("shifting").set("coefficient", 0.05, "Xu et al. particle shifting coefficient C (0: off, which Lagrangian particles survive only at low Re)");
}

FlowCase<3> abcCase(FlowSettings& s, const Teuchos::ParameterList& deck) {
  const double a = amplitude(deck);
  return periodicCase<3>(s, deck, AbcFlow{a, a, a, s.viscosity, s.density, wavenumber(deck)},
                         "exact decaying ABC flow at the particles' positions (pressure: zero mean)");
}

}  // namespace

std::unique_ptr<Scene> makeTaylorGreenScene() {
  FlowSceneSpec<2> spec{"taylor_green_2d", "2D Taylor-Green vortex in the periodic box [0, 2 pi]^2, against its exact solution", Boundaries::Periodic};
  spec.keys = [](Teuchos::ParameterList& p) {
    periodicKeys(p, 1.0, 0.5, 64, "velocity amplitude U");
    shiftingByDefault(p);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& deck, MPI_Comm) {
    return periodicCase<2>(s, deck, TaylorGreen{amplitude(deck), s.viscosity, s.density, wavenumber(deck)},
                           "exact Taylor-Green vortex at the particles' positions (pressure: zero mean)");
  };
  return makeFlowScene(std::move(spec));
}

std::unique_ptr<Scene> makeAbcScene() {
  FlowSceneSpec<3> spec{"abc_3d", "3D decaying ABC (Beltrami) flow, A = B = C = flow.amplitude, in [0, 2 pi]^3, against its exact solution",
                        Boundaries::Periodic};
  spec.keys = [](Teuchos::ParameterList& p) {
    periodicKeys(p, 0.1, 1.0, 24, "A = B = C");
    shiftingByDefault(p);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& deck, MPI_Comm) { return abcCase(s, deck); };
  return makeFlowScene(std::move(spec));
}

/// The benchmark: ABC flow sized per rank (the global lattice grows with the rank count).
std::unique_ptr<Scene> makeBenchScene() {
  FlowSceneSpec<3> spec{"bench_3d", "benchmark: 3D ABC flow sized per rank, warm-up then timed steps, FOM particle-steps/s, VALID or INVALID",
                        Boundaries::Periodic};
  spec.keys = [](Teuchos::ParameterList& p) {
    periodicKeys(p, 0.1, 1.0, 32, "A = B = C");
    benchmarkParameters(p);
  };
  spec.build = [](FlowSettings& s, const Teuchos::ParameterList& deck, MPI_Comm comm) {
    int ranks = 1;
    MPI_Comm_size(comm, &ranks);
    s.resolution = std::max(16, static_cast<int>(std::lround(std::cbrt(static_cast<double>(s.benchmark->particles_per_rank) * ranks))));
    return abcCase(s, deck);
  };
  return makeFlowScene(std::move(spec));
}

}  // namespace Isph
