// SPDX-License-Identifier: BSD-3-Clause
// The implicit systems on Tpetra/Belos/MueLu, under mpirun -np 1, 2, 4: the assembled matrices
// apply as the kernels do; GMRES + MueLu recovers a discrete solution to solver tolerance, the
// periodic Poisson problem's constant null space is removed by pinning, and the solution does
// not depend on the rank count.
#include "DistributedLattice.hpp"
#include <gtest/gtest.h>
#include <kernels/WendlandC2.hpp>
#include <src/Discretization.hpp>
#include <src/LinearSystems.hpp>
#include <cmath>
#include <map>

using namespace Isph;

namespace {

template <class V> auto host(const V& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

Teuchos::ParameterList systemParams(const std::string& solver) {
  Teuchos::ParameterList p;
  p.set("solver", solver);
  p.sublist("preconditioner").set("reuse", std::string("refresh"));
  p.sublist("Belos").set("Convergence Tolerance", 1e-11);
  p.sublist("Belos").set("Maximum Iterations", 500);
  p.sublist("Belos").set("Num Blocks", 100);
  p.sublist("Belos").set("Implicit Residual Scaling", std::string("Norm of RHS"));
  p.sublist("Belos").set("Explicit Residual Scaling", std::string("Norm of RHS"));
  p.sublist("MueLu").set("verbosity", std::string("none"));
  p.sublist("MueLu").set("coarse: type", std::string("KLU2"));
  p.sublist("MueLu").set("reuse: type", std::string("RAP"));
  p.sublist("MueLu").set("coarse: max size", 500);
  setCoarsestOnOneRank(p.sublist("MueLu"));  // as the decks (KLU2 of Trilinos 13.2 needs it on more than one rank)
  return p;
}

struct Solution {
  std::map<GO, std::vector<double>> by_gid;  // p (discrete rhs), p (analytic rhs), u0, u1, A_H u0
  int poisson_iterations = 0, helmholtz_iterations = 0;
  double error_discrete = 0, error_analytic = 0, error_helmholtz = 0, error_apply = 0;
};

/// `in_place`: the systems in turn, the Laplacian's rows written into the matrices' storage
/// (LinearSystems::rowsInPlace), Helmholtz filled and solved before Poisson (the step's order).
/// `filter` > 0: the Poisson preconditioner on the matrix without its weak entries.
Solution solveOn(MPI_Comm comm, bool in_place = false, double filter = 0.0) {
  const int m = 40;
  const double L = 2.0 * M_PI, dx = L / m, c = 0.7;
  const Box<2> box{{0.0, 0.0}, {L, L}, {true, true}};
  auto P = IsphTest::partitionedLattice<2>(comm, box, {m, m}, 0.2);
  Discretization<2, WendlandC2<2>> disc(comm, box, WendlandC2<2>(1.5 * dx), 0.0);
  disc.rebuild(P);
  disc.refresh(P);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  MatrixPattern pattern;
  fillMatrixPattern(disc.columns(), disc.neighbors(), pattern);
  const int n = P.n_owned;
  ColumnsView coords("Isph::Test::coords", n, 2);
  const auto x = P.x;
  const auto gid = P.gid;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        coords(i, 0) = x(i, 0);
        coords(i, 1) = x(i, 1);
      });
  int pin = -1;  // the owner of global id 0 pins it
  {
    auto g = host(P.gid);
    for (int i = 0; i < n; ++i)
      if (g(i) == 0) pin = i;
  }
  Teuchos::ParameterList poisson = systemParams("GMRES");
  poisson.sublist("preconditioner").set("filter", filter);
  LinearSystems sys(comm, systemParams("GMRES"), poisson, true, in_place);
  NullSpaceTreatment ns;
  ns.kind = NullSpaceTreatment::Kind::Pin;
  ns.pin_row = pin;
  sys.setColumns(disc.columns(), coords, ns);
  sys.setPattern(pattern);
  ScalarView<MemSpace> rows = in_place ? sys.rowsInPlace() : ScalarView<MemSpace>("Isph::Test::rows", disc.neighbors().numPairs());
  EXPECT_EQ(rows.extent(0), disc.neighbors().numPairs());
  disc.laplacianRows(P, rows);
  if (!in_place) sys.fillPoisson(rows);
  sys.fillHelmholtz(rows, c);

  // exact fields (with ghosts) and their discrete images under the kernels
  ScalarView<MemSpace> pe("Isph::Test::pe", P.size()), lap_pe("Isph::Test::lap", n), u0("Isph::Test::u0", P.size()), u1("Isph::Test::u1", P.size());
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, P.size()), KOKKOS_LAMBDA(int i) {
        pe(i) = Kokkos::Experimental::sin(x(i, 0)) * Kokkos::Experimental::cos(2.0 * x(i, 1));
        u0(i) = Kokkos::Experimental::cos(x(i, 1));
        u1(i) = Kokkos::Experimental::sin(x(i, 0) + x(i, 1));
      });
  disc.laplacian(P, pe, lap_pe);
  ScalarView<MemSpace> lap_u0("Isph::Test::lu0", n), lap_u1("Isph::Test::lu1", n);
  disc.laplacian(P, u0, lap_u0);
  disc.laplacian(P, u1, lap_u1);

  // Helmholtz, two columns at once: rhs (I - cL) u
  ColumnsView hb("Isph::Test::hb", n, 2), hx("Isph::Test::hx", n, 2), hu("Isph::Test::hu", n, 2), hy("Isph::Test::hy", n, 2);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        hb(i, 0) = u0(i) - c * lap_u0(i);
        hb(i, 1) = u1(i) - c * lap_u1(i);
        hu(i, 0) = u0(i);
        hu(i, 1) = u1(i);
      });
  sys.applyHelmholtz(hu, hy);
  const auto s3 = sys.solveHelmholtz(hb, hx);
  EXPECT_TRUE(s3.converged);

  // Poisson, discrete right-hand side -L p_e: the solution is p_e up to a constant
  ColumnsView b("Isph::Test::b", n, 1), sol("Isph::Test::sol", n, 1), b2("Isph::Test::b2", n, 1), sol2("Isph::Test::sol2", n, 1);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        b(i, 0) = -lap_pe(i);
        b2(i, 0) = 5.0 * pe(i);  // -laplacian of p_e, analytically
      });
  if (in_place) sys.fillPoisson(rows);  // turns the Helmholtz matrix into Poisson's
  const auto s1 = sys.solvePoisson(b, sol);
  const auto s2 = sys.solvePoisson(b2, sol2);
  EXPECT_TRUE(s1.converged && s2.converged);
  Solution out;
  out.poisson_iterations = s1.iterations;
  out.helmholtz_iterations = s3.iterations;
  auto hpe = host(pe);
  auto hs1 = host(sol);
  auto hs2 = host(sol2);
  auto hhx = host(hx);
  auto hhy = host(hy);
  auto hhb = host(hb);
  auto hu_ = host(hu);
  auto g = host(P.gid);
  // remove the means (the null space) before comparing
  double local[3] = {0, 0, 0}, sum[3];
  for (int i = 0; i < n; ++i) {
    local[0] += hs1(i, 0) - hpe(i);
    local[1] += hs2(i, 0) - hpe(i);
  }
  local[2] = n;
  MPI_Allreduce(local, sum, 3, MPI_DOUBLE, MPI_SUM, comm);
  const double shift1 = sum[0] / sum[2], shift2 = sum[1] / sum[2];
  double err[4] = {0, 0, 0, 0}, errs[4];
  for (int i = 0; i < n; ++i) {
    err[0] = std::max(err[0], std::abs(hs1(i, 0) - shift1 - hpe(i)));
    err[1] = std::max(err[1], std::abs(hs2(i, 0) - shift2 - hpe(i)));
    for (int k = 0; k < 2; ++k) {
      err[2] = std::max(err[2], std::abs(hhx(i, k) - hu_(i, k)));
      err[3] = std::max(err[3], std::abs(hhy(i, k) - hhb(i, k)));
    }
    out.by_gid[g(i)] = {hs1(i, 0) - shift1, hs2(i, 0) - shift2, hhx(i, 0), hhx(i, 1), hhy(i, 0)};
  }
  MPI_Allreduce(err, errs, 4, MPI_DOUBLE, MPI_MAX, comm);
  out.error_discrete = errs[0];
  out.error_analytic = errs[1];
  out.error_helmholtz = errs[2];
  out.error_apply = errs[3];
  return out;
}

}  // namespace

TEST(LinearSystems, PoissonAndHelmholtzSolveAndAgreeWithOneRank) {
  const Solution d = solveOn(MPI_COMM_WORLD);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("  poisson: %d iterations, discrete-rhs error %.2e, analytic-rhs error %.2e; helmholtz: %d iterations, error %.2e\n", d.poisson_iterations,
                d.error_discrete, d.error_analytic, d.helmholtz_iterations, d.error_helmholtz);
  EXPECT_LT(d.error_apply, 1e-12) << "assembled Helmholtz matrix applies as the kernels";
  EXPECT_LT(d.error_discrete, 1e-8) << "GMRES + MueLu recovers the discrete solution";
  EXPECT_LT(d.error_helmholtz, 1e-9);
  // the analytic right-hand side checks that the right PDE is solved (a sign or scale slip gives
  // O(1)); what remains is the operator's discretization error (2.0e-2 of a unit amplitude here)
  EXPECT_LT(d.error_analytic, 5e-2) << "discretization error of the corrected Laplacian at 40 x 40";
  EXPECT_LT(d.poisson_iterations, 60);
  const Solution one = solveOn(MPI_COMM_SELF);
  double worst = 0.0;
  for (const auto& kv : d.by_gid)
    for (std::size_t c = 0; c < kv.second.size(); ++c) worst = std::max(worst, std::abs(kv.second[c] - one.by_gid.at(kv.first)[c]));
  EXPECT_LT(worst, 1e-8) << "solutions independent of the rank count";
}

TEST(LinearSystems, RowsInPlaceSolveAsSeparateRows) {
  // one values array for the rows and both matrices (Helmholtz as A_H / c with its right-hand
  // side scaled, Poisson restored exactly from the kept diagonal): the same solutions and product
  const Solution a = solveOn(MPI_COMM_WORLD), b = solveOn(MPI_COMM_WORLD, true);
  EXPECT_EQ(a.poisson_iterations, b.poisson_iterations);
  EXPECT_EQ(a.helmholtz_iterations, b.helmholtz_iterations);
  double worst[5] = {0, 0, 0, 0, 0};
  for (const auto& kv : a.by_gid)
    for (std::size_t c = 0; c < kv.second.size(); ++c) worst[c] = std::max(worst[c], std::abs(kv.second[c] - b.by_gid.at(kv.first)[c]));
  EXPECT_EQ(worst[0], 0.0) << "Poisson, discrete rhs: the same matrix, bit for bit";
  EXPECT_EQ(worst[1], 0.0) << "Poisson, analytic rhs";
  EXPECT_LT(std::max(worst[2], worst[3]), 1e-12) << "Helmholtz solution (scaled system)";
  EXPECT_LT(worst[4], 1e-12) << "Helmholtz product";
  EXPECT_LT(b.error_apply, 1e-12);
}

TEST(LinearSystems, PreconditionerOnTheFilteredMatrixSolvesTheFullOne) {
  // the hierarchy on the matrix without its weak entries (lumped): GMRES still solves the full
  // matrix to its tolerance (a sparser preconditioner changes the iterations, not the solution)
  const Solution a = solveOn(MPI_COMM_WORLD), b = solveOn(MPI_COMM_WORLD, true, 0.3);
  EXPECT_LT(b.error_discrete, 1e-8);
  double worst = 0.0;
  for (const auto& kv : a.by_gid) worst = std::max(worst, std::abs(kv.second[0] - b.by_gid.at(kv.first)[0]));
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(b.poisson_iterations, 60) << "a preconditioner still";
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("  poisson iterations: %d on the matrix, %d on the filtered matrix\n", a.poisson_iterations, b.poisson_iterations);
}

namespace {
/// The Laplacian of `disc`'s pairs where the particles are now as the Poisson system of `sys`
/// (after a neighbour rebuild: new columns first; else a new pattern on the same columns, as
/// each step selects its pairs), solved for the right-hand side -L sin(x) cos(2y); the
/// solution (mean removed) by global id.
struct PoissonRun {
  SolveStats stats;
  std::map<GO, double> by_gid;
};
PoissonRun solveHere(MPI_Comm comm, LinearSystems& sys, Discretization<2, WendlandC2<2>>& disc, Particles<2>& P, bool rebuild) {
  if (rebuild) {
    sys.release();
    disc.rebuild(P);
  } else {
    disc.select(P);
  }
  disc.refresh(P);
  const int n = P.n_owned;
  ColumnsView coords("Isph::Test::coords", n, 2), b("Isph::Test::b", n, 1), sol("Isph::Test::sol", n, 1);
  NullSpaceTreatment ns;
  ns.kind = NullSpaceTreatment::Kind::Pin;
  auto g = host(P.gid);
  for (int i = 0; i < n; ++i)
    if (g(i) == 0) ns.pin_row = i;
  if (rebuild) sys.setColumns(disc.columns(), coords, ns);
  MatrixPattern pattern;
  fillMatrixPattern(disc.columns(), disc.neighbors(), pattern);
  sys.setPattern(pattern);
  ScalarView<MemSpace> rows("Isph::Test::rows", disc.neighbors().numPairs()), f("Isph::Test::f", P.size()), lap("Isph::Test::lap", n);
  disc.laplacianRows(P, rows);
  sys.fillPoisson(rows);
  const auto x = P.x;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, P.size()),
      KOKKOS_LAMBDA(int i) { f(i) = Kokkos::Experimental::sin(x(i, 0)) * Kokkos::Experimental::cos(2.0 * x(i, 1)); });
  disc.laplacian(P, f, lap);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) { b(i, 0) = -lap(i); });
  PoissonRun out;
  out.stats = sys.solvePoisson(b, sol);
  auto hs = host(sol);
  double local[2] = {0.0, double(n)}, sum[2];
  for (int i = 0; i < n; ++i) local[0] += hs(i, 0);
  MPI_Allreduce(local, sum, 2, MPI_DOUBLE, MPI_SUM, comm);
  for (int i = 0; i < n; ++i) out.by_gid[g(i)] = hs(i, 0) - sum[0] / sum[1];
  return out;
}

double maxDifference(MPI_Comm comm, const PoissonRun& a, const PoissonRun& b) {
  double worst = 0.0;
  for (const auto& kv : a.by_gid) worst = std::max(worst, std::abs(kv.second - b.by_gid.at(kv.first)));
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, comm);
  return worst;
}
}  // namespace

TEST(LinearSystems, RefreshEveryAppliesTheHierarchyAsItIsInBetween) {
  // preconditioner.refresh_every 2 on a filtered matrix: built, applied as it is to the next
  // matrix (the particles moved: a new pattern on the same columns), refreshed on the one
  // after; a neighbour rebuild builds a new one. Each solve gives what a fresh hierarchy gives,
  // to the solver's tolerance.
  MPI_Comm comm = MPI_COMM_WORLD;
  const int m = 40;
  const double L = 2.0 * M_PI, dx = L / m;
  const Box<2> box{{0.0, 0.0}, {L, L}, {true, true}};
  auto P = IsphTest::partitionedLattice<2>(comm, box, {m, m}, 0.2);
  Teuchos::ParameterList poisson = systemParams("GMRES");
  poisson.sublist("preconditioner").set("filter", 0.2);
  poisson.sublist("preconditioner").set("refresh_every", 2);
  LinearSystems sys(comm, systemParams("GMRES"), poisson, false);
  Discretization<2, WendlandC2<2>> disc(comm, box, WendlandC2<2>(1.5 * dx), 0.5 * dx);  // a skin: the pairs move within the columns
  using S = SolveStats::Setup;
  const auto x = P.x;
  const int n = P.n_owned;
  const auto move = [&] {  // a smooth displacement of 0.05 dx that keeps every particle in the box
    Kokkos::parallel_for(
        Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
          const double a = x(i, 0), c = x(i, 1);
          x(i, 0) = a + 0.05 * dx * Kokkos::Experimental::sin(a) * Kokkos::Experimental::cos(c);
          x(i, 1) = c + 0.05 * dx * Kokkos::Experimental::sin(c) * Kokkos::Experimental::cos(a);
        });
  };
  for (const S expected : {S::Built, S::Applied, S::Refreshed, S::Applied, S::Built}) {
    const bool rebuild = expected == S::Built;
    const PoissonRun run = solveHere(comm, sys, disc, P, rebuild);
    EXPECT_EQ(run.stats.setup, expected);
    EXPECT_TRUE(run.stats.converged);
    LinearSystems fresh(comm, systemParams("GMRES"), poisson, false);
    Discretization<2, WendlandC2<2>> fresh_disc(comm, box, WendlandC2<2>(1.5 * dx), 0.5 * dx);
    const PoissonRun reference = solveHere(comm, fresh, fresh_disc, P, true);
    EXPECT_EQ(reference.stats.setup, S::Built);
    EXPECT_LT(maxDifference(comm, run, reference), 1e-8);
    move();
    disc.halo().update(P.x, true);
  }
}
