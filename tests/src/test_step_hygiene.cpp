// SPDX-License-Identifier: BSD-3-Clause
// Hot-loop hygiene, checked with Kokkos Tools callbacks: a time step after the first (no
// neighbour rebuild due) makes no deep copy of isph's data and no allocation above 4 KiB, except
// the short allow-lists below (each entry says why), so the step would run unchanged on a GPU
// build: no host round trips, no per-step allocation of particle-sized arrays.
#include "DistributedLattice.hpp"
#include <gtest/gtest.h>
#include <kernels/WendlandC2.hpp>
#include <references/AnalyticFlows.hpp>
#include <kernels/DropletSums.hpp>
#include <src/ElectrokineticForce.hpp>
#include <src/Multiphase.hpp>
#include <src/PassiveSpecies.hpp>
#include <src/ProjectionSolver.hpp>
#include <src/WalledLattice.hpp>
#include <map>
#include <set>
#include <string>

using namespace Isph;

namespace {

struct Events {
  std::map<std::string, std::uint64_t> deep_copies;        // "dst <- src" labels -> largest size
  std::map<std::string, std::uint64_t> large_allocations;  // label -> largest size
} events;
bool recording = false;

void onDeepCopy(Kokkos::Tools::SpaceHandle, const char* dst, const void*, Kokkos::Tools::SpaceHandle, const char* src, const void*, uint64_t size) {
  if (recording) {
    auto& s = events.deep_copies[std::string(dst) + " <- " + src];
    s = std::max(s, size);
  }
}
void onAllocate(Kokkos::Tools::SpaceHandle, const char* label, const void*, uint64_t size) {
  if (recording && size > 4096) {
    auto& s = events.large_allocations[label];
    s = std::max<std::uint64_t>(s, size);
  }
}

/// What a step may do inside Trilinos, and why. Everything labelled Isph:: is never allowed.
/// (Amesos2's per-solve gather of a coarse level spread over ranks, allowed before, is gone: the
/// coarsest level sits on one rank, setCoarsestOnOneRank.)
const std::vector<std::pair<std::string, std::string>> allowed_allocations = {
    {"MV::DualView", "Belos 13.2 GMRES allocates its Krylov basis (Num Blocks + 1 vectors) in every solve()"},
};
const std::vector<std::pair<std::string, std::string>> allowed_copies = {
    {"MV::DualView <- MV::DualView", "Belos copies Krylov vectors with Tpetra::deep_copy (device to device on a GPU build)"},
    {"MV::DualView <- dst", "Tpetra MultiVector assign inside Belos (device to device)"},
    {"dst <- MV::DualView", "Tpetra MultiVector assign inside Belos (device to device)"},
};
constexpr std::uint64_t scalar_copy_bytes = 1024;  // unlabelled copies this small: reduction results (dots, norms)

Teuchos::ParameterList systemParams() {
  Teuchos::ParameterList p;
  p.set("solver", std::string("GMRES"));
  p.sublist("preconditioner").set("reuse", std::string("refresh"));  // the default: the fine smoother on each step's matrix
  p.sublist("Belos").set("Convergence Tolerance", 1e-10);
  p.sublist("Belos").set("Num Blocks", 50);
  p.sublist("MueLu").set("verbosity", std::string("none"));
  p.sublist("MueLu").set("coarse: type", std::string("KLU2"));
  p.sublist("MueLu").set("coarse: max size", 100);  // a coarse level well below the fine one, as the decks' 500 at scale
  setCoarsestOnOneRank(p.sublist("MueLu"));         // as the decks
  return p;
}

}  // namespace

/// Steps `solver` once (building everything), records two more, and checks what they did.
template <class Solver> void checkTwoSteps(Solver& solver) {
  namespace KT = Kokkos::Tools::Experimental;
  events = Events();
  KT::set_begin_deep_copy_callback(onDeepCopy);
  KT::set_allocate_data_callback(onAllocate);
  solver.step();  // builds everything
  recording = true;
  solver.step();
  solver.step();
  recording = false;
  KT::set_begin_deep_copy_callback(nullptr);
  KT::set_allocate_data_callback(nullptr);
  ASSERT_EQ(solver.counts().rebuilds, 1) << "the recorded steps must not rebuild";
  ASSERT_FALSE(solver.failed()) << solver.failure();
  // Tpetra 13.2 builds a graph from a local graph with a host mirror of its row offsets: one
  // copy of n + 1 offsets per step, since the pattern (the pairs within the support) is new
  // every step. Nothing pair-sized may be copied.
  const std::uint64_t offsets_bytes = sizeof(size_t) * (solver.particles().n_owned + 1);
  for (const auto& [what, size] : events.deep_copies) {
    bool ok = what.find("Isph::") == std::string::npos && (what == " <- " ? size <= scalar_copy_bytes : false);
    ok = ok || (what == "dst <- Isph::NeighborList::offset" && size <= offsets_bytes);
    for (const auto& a : allowed_copies) ok = ok || what == a.first;
    if (!ok) ADD_FAILURE() << "deep copy in a time step: " << what << " (" << size << " bytes)";
  }
  // The step's new matrices (a new pattern every step) import into column-Map vectors of their
  // own at their first products: Tpetra allocates those vectors ("MV::DualView", above) and their
  // 'exports' / 'imports' buffers (CrsGraph::setAllIndices takes a graph's indices once, so no
  // matrix can keep them across patterns). Those buffers hold a value per vector (up to Dim = 2)
  // and ghost: a rank imports its own ghosts and exports the other ranks' ghosts it owns, at most
  // all of theirs. Nothing bigger may appear under those labels.
  const auto& P = solver.particles();
  long long ghosts[2] = {P.n_ghost, P.n_ghost};  // this rank's, everybody's
  MPI_Allreduce(MPI_IN_PLACE, &ghosts[1], 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  const long long others = std::max(ghosts[0], ghosts[1] - ghosts[0]);
  const std::uint64_t halo_bytes = sizeof(double) * 2 * static_cast<std::uint64_t>(others);
  for (const auto& [label, size] : events.large_allocations) {
    bool ok = false;
    for (const auto& a : allowed_allocations) ok = ok || label.rfind(a.first, 0) == 0;
    ok = ok || (label == "dst" && size <= offsets_bytes);                           // the row offsets' host mirror (above)
    ok = ok || ((label == "exports" || label == "imports") && size <= halo_bytes);  // the new matrices' import buffers
    if (!ok) ADD_FAILURE() << "allocation in a time step: '" << label << "' " << size << " bytes";
  }
}

/// Taylor-Green on a periodic lattice, with the corrected SPH operators (mls_order 0) or MLS,
/// Lagrangian or ALE particles.
void taylorGreen(int mls_order, Motion motion = Motion::Lagrangian) {
  const int m = 32;
  const double L = 2.0 * M_PI, dx = L / m;
  const Box<2> box{{0.0, 0.0}, {L, L}, {true, true}};
  const TaylorGreen flow{1.0, 1.0, 1.0};
  auto P = makeLatticeParticles<2>(MPI_COMM_WORLD, box, {m, m}, 0.0, 1, InitialLayout::Blocks);
  {
    const auto x = P.x, u = P.u;
    const auto p = P.p;
    Kokkos::parallel_for(
        Kokkos::RangePolicy<ExecSpace>(0, P.n_owned), KOKKOS_LAMBDA(int i) {
          double xi[2] = {x(i, 0), x(i, 1)}, ue[2];
          flow.velocity(xi, 0.0, ue);
          u(i, 0) = ue[0];
          u(i, 1) = ue[1];
          p(i) = flow.pressure(xi, 0.0);
        });
  }
  ProjectionSettings s;
  s.dt = 0.02;
  s.skin = (motion == Motion::Ale ? 2.0 : 1.0) * dx;  // no rebuild for the recorded steps: they move < 0.2 dx each (ALE: plus its shift bound)
  s.mls_order = mls_order;
  s.motion = motion;
  s.shifting = motion == Motion::Ale ? 0.05 : 0.0;
  PhaseTimer timer(projectionPhases());
  ProjectionSolver<2, WendlandC2<2>> solver(MPI_COMM_WORLD, box, WendlandC2<2>(1.5 * dx), s, systemParams(), systemParams(), std::move(P), timer);
  checkTwoSteps(solver);
}

TEST(StepHygiene, NoDeepCopyOrLargeAllocationAfterTheFirstStep) {
  taylorGreen(0);
}
TEST(StepHygiene, MlsOperators) {
  taylorGreen(4);
}
TEST(StepHygiene, AleParticles) {
  // on 2 and 4 ranks its step allocates Tpetra's 'exports' and 'imports' above 4 KiB (4,608 and
  // 5,120 bytes: the new matrices' import buffers, checkTwoSteps); the Lagrangian case's halo is
  // thinner (skin dx, not 2 dx), so its buffers stay below the 4 KiB the check looks at
  taylorGreen(0, Motion::Ale);
}

/// Two fluids (density ratio 10, viscosity ratio 2) with surface tension: a droplet in a periodic
/// box, Lagrangian particles; every step the smoothed colour, the materials, the variable-
/// coefficient rows and the surface force.
TEST(StepHygiene, TwoFluidsWithSurfaceTension) {
  const int m = 32;
  const double L = 1.0, dx = L / m;
  const Box<2> box{{0.0, 0.0}, {L, L}, {true, true}};
  // perturbed: on the exact lattice (a droplet starts at rest) the first step's pairs miss those at
  // exactly the support's radius, which the next steps' motion adds (more than the lists' room)
  auto P = makeLatticeParticles<2>(MPI_COMM_WORLD, box, {m, m}, 0.1, 1, InitialLayout::Blocks);
  P.enableColour();
  const double centre[2] = {0.5, 0.5};
  dropletColour(ExecSpace(), P.n_owned, centre, 0.25, ConstPointView<2, MemSpace>(P.x), P.colour);
  MultiphaseSettings mp;
  mp.fluids.density[1] = 10.0;
  mp.fluids.viscosity[0] = 0.05;
  mp.fluids.viscosity[1] = 1.0;
  mp.sigma = 1.0;
  mp.spacing = dx;
  Multiphase<2, WendlandC2<2>> piece(mp);
  ProjectionSettings s;
  s.dt = 0.001;
  s.viscosity = 0.05;
  s.skin = dx;
  PhaseTimer timer(projectionPhases());
  ProjectionSolver<2, WendlandC2<2>> solver(MPI_COMM_WORLD, box, WendlandC2<2>(1.5 * dx), s, systemParams(), systemParams(), std::move(P), timer, {}, {&piece});
  checkTwoSteps(solver);
}

/// A channel with a moving wall (the wall rows, the mirror, the Neumann rows), Lagrangian and with
/// fixed particles (the advection rows); with `pieces`, the electrokinetics piece (its double
/// layer solved in every step of moving particles) and, for fixed particles, a passive species
/// (its advection-diffusion solve in every step).
void walledChannel(bool move, bool pieces = false) {
  const int m = 24, layers = 3;
  const double dx = 1.0 / m;
  Box<2> fluid{{0.0, 0.0}, {16 * dx, 1.0}, {true, false}};
  Box<2> box = fluid;
  box.lo[1] = -layers * dx;
  box.hi[1] = 1.0 + layers * dx;
  std::vector<Solid> solids(2);
  solids[0].b[1] = 1.0;  // y = 0, normal into the fluid
  solids[1].a[1] = 1.0;
  solids[1].b[1] = -1.0;
  solids[1].velocity[0] = 1.0;  // moving upper wall
  const Geometry<2> geometry(solids, box);
  WalledCounts counts;
  auto P = makeWalledParticles<2>(MPI_COMM_WORLD, box, fluid, {16, m + 2 * layers}, dx, layers * dx, geometry, counts);
  ProjectionSettings s;
  s.dt = 0.005;
  s.skin = 1.0 * dx;
  s.body_force[0] = 8.0;
  s.motion = move ? Motion::Lagrangian : Motion::Fixed;
  s.wall_min_distance = 0.25 * dx;
  PhaseTimer timer(projectionPhases());
  ElectrokineticSettings ek;
  ek.pb.debye_length = 0.1;
  ek.wall.base = {{-1.0, -1.0}};
  ek.zeta[0] = ek.zeta[1] = -1.0;
  ek.field[0] = 1.0;
  ek.solver = systemParams();
  SpeciesSettings sp;
  sp.solver = systemParams();
  ElectrokineticForce<2, WendlandC2<2>> force(MPI_COMM_WORLD, ek);
  PassiveSpecies<2, WendlandC2<2>> species(MPI_COMM_WORLD, sp);
  PhysicsList<2, WendlandC2<2>> physics;
  if (pieces) physics.push_back(&force);
  if (pieces && !move) physics.push_back(&species);
  ProjectionSolver<2, WendlandC2<2>> solver(MPI_COMM_WORLD, box, WendlandC2<2>(1.5 * dx), s, systemParams(), systemParams(), std::move(P), timer, {}, physics);
  checkTwoSteps(solver);
}

TEST(StepHygiene, WalledChannelLagrangian) {
  walledChannel(true);
}
TEST(StepHygiene, WalledChannelFixedParticles) {
  walledChannel(false);
}
TEST(StepHygiene, ElectrokineticsLagrangian) {
  walledChannel(true, true);
}
TEST(StepHygiene, ElectrokineticsAndSpeciesFixedParticles) {
  walledChannel(false, true);
}
