// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A passive species as a step piece (StepPhysics): a concentration c carried by the flow
/// and diffusing (D), c^{n+1} from the theta scheme on the rows D lap - u^{n+1} . grad (the
/// Eulerian form: fixed particles) with zero-flux walls, one GMRES + multigrid solve per step
/// (kernels/ScalarTransport.hpp, ScalarSystem). Reports its mass (conserved by zero-flux walls to
/// the solver's tolerance) and a mixing index 1 - sigma(c) / sigma(c_0) against time.
#include "PoissonBoltzmann.hpp"  // foldScalarWalls, ScalarSystem
#include "SpeciesSettings.hpp"
#include "StepPhysics.hpp"
#include <kernels/FieldCopy.hpp>
#include <kernels/ScalarTransport.hpp>
#include <cmath>
#include <utility>
#include <vector>

namespace Isph {

template <int Dim, class Kernel> class PassiveSpecies : public StepPhysics<Dim, Kernel> {
public:
  PassiveSpecies(MPI_Comm comm, const SpeciesSettings& s) : comm_(comm), s_(s), system_(comm, "species", s.solver) {}

  const char* name() const override { return "species"; }

  void rebuilt(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P) override {
    ColumnsView x("Isph::Species::coordinates", P.n_owned, Dim);
    copyRows<Dim>(ExecSpace(), P.n_owned, P.x, x);
    system_.setColumns(disc.columns(), x);
    if (c_.extent(0) == 0) {  // the first rebuild: the two streams
      c_ = ScalarView<MemSpace>("Isph::Species::c", P.capacity());
      twoStreams(ExecSpace(), P.n_owned, s_.axis, s_.interface, s_.width, ConstPointView<Dim, MemSpace>(P.x), c_);
      n_owned_ = P.n_owned;
    } else if (static_cast<int>(c_.extent(0)) < P.capacity()) {
      Kokkos::resize(c_, P.capacity());
    }
  }

  std::string geometry(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, const MatrixPattern& pattern) override {
    if (P.n_owned != n_owned_) return "the species needs particles that stay where they are (particles.move: fixed)";
    pattern_ = pattern;
    system_.setPattern(pattern);
    const size_t nnz = pattern.entries.extent(0);
    laplacian_ = ScalarView<MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Species::laplacian"), nnz);
    rows_ = ScalarView<MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Species::rows"), nnz);
    known_ = ScalarView<MemSpace>("Isph::Species::known", P.n_owned);
    zero_ = ScalarView<MemSpace>("Isph::Species::zeroFlux", P.capacity());
    b_ = ColumnsView("Isph::Species::b", P.n_owned, 1);
    x_ = ColumnsView("Isph::Species::x", P.n_owned, 1);
    disc.laplacianRows(P, laplacian_);  // the corrected Laplacian at the current (fixed) positions
    return "";
  }

  std::string advance(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, double dt) override {
    const ExecSpace space;
    const int nf = disc.numFluid();
    if (history_.empty()) {  // c^0 with the volumes of the first step
      const MixingSums m = sums(nf, P);
      mass0_ = m.vc;
      sigma0_ = sigma(m);
      history_.emplace_back(0.0, 0.0);
    }
    copyValues(space, laplacian_, rows_);
    disc.addConvection(P, P.u, -1.0 / s_.diffusivity, rows_);  // lap - (u / D) . grad
    foldScalarWalls(space, disc.neighborhood(), nf, disc.mirror(), ScalarWall::Neumann, Kokkos::View<const int*, MemSpace>(P.kind),
                    ConstScalarView<MemSpace>(P.depth), ConstPointView<Dim, MemSpace>(P.normal), ConstScalarView<MemSpace>(zero_), rows_, known_);
    disc.halo().update(c_);
    const double D = s_.diffusivity;
    scalarThetaSystem(space, disc.neighborhood(), nf, s_.theta * dt * D, (1.0 - s_.theta) * dt * D, Kokkos::View<const size_t*, MemSpace>(pattern_.diag),
                      ConstScalarView<MemSpace>(rows_), ConstScalarView<MemSpace>(c_), system_.values(), b_);
    system_.filled();
    copyGuess(P.n_owned);
    const SolveStats st = system_.solve(b_, x_);
    iterations_.add(st);
    if (!st.converged) return "the species' solve (solver.species) did not converge" + (st.message.empty() ? std::string() : ": " + st.message);
    const auto x = x_;
    const auto c = c_;
    Kokkos::parallel_for(
        "Isph::Species::update", Kokkos::RangePolicy<ExecSpace>(0, nf), KOKKOS_LAMBDA(int i) { c(i) = x(i, 0); });
    fluid_ = nf;
    return "";
  }

  void observe(MPI_Comm, const Particles<Dim>& P, double t) override {
    while (next_sample_ <= 5) {
      const double ts = s_.time_end / std::pow(2.0, 5 - next_sample_);
      if (t < ts * (1.0 - 1e-9)) break;
      history_.emplace_back(t, mixing(sums(fluid_, P)));
      ++next_sample_;
    }
  }

  std::vector<std::pair<std::string, ConstScalarView<MemSpace>>> outputFields() const override { return {{"species", c_}}; }

  void report(YamlNode& e, MPI_Comm) const override {
    e["diffusivity"] = s_.diffusivity;
    const double mass = last_.vc;  // at the last sample (t_end)
    e["mass_initial"] = mass0_;
    e["mass_relative_change"] = mass0_ != 0.0 ? (mass - mass0_) / std::abs(mass0_) : mass;
    e["mixing_index"] = history_.empty() ? 0.0 : history_.back().second;
    for (std::size_t k = 0; k < history_.size(); ++k) {
      YamlNode& h = e["history"][std::to_string(k)];
      h["t"] = history_[k].first;
      h["mixing_index"] = history_[k].second;
    }
    YamlNode& it = e["iterations"];
    it["mean"] = iterations_.mean();
    it["max"] = iterations_.max;
  }

private:
  MixingSums sums(int n_fluid, const Particles<Dim>& P) const {
    MixingSums m = mixingSums(ExecSpace(), n_fluid, ConstScalarView<MemSpace>(P.volume), ConstScalarView<MemSpace>(c_));
    MPI_Allreduce(MPI_IN_PLACE, &m.volume, MixingSums::n, MPI_DOUBLE, MPI_SUM, comm_);
    last_ = m;
    return m;
  }
  static double sigma(const MixingSums& m) {
    const double mean = m.vc / m.volume;
    return std::sqrt(std::max(m.vc2 / m.volume - mean * mean, 0.0));
  }
  double mixing(const MixingSums& m) const { return sigma0_ > 0.0 ? 1.0 - sigma(m) / sigma0_ : 0.0; }
  void copyGuess(int n) {
    const auto x = x_;
    const auto c = c_;
    Kokkos::parallel_for(
        "Isph::Species::guess", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) { x(i, 0) = c(i); });
  }

  MPI_Comm comm_;
  SpeciesSettings s_;
  ScalarSystem system_;
  MatrixPattern pattern_;
  ScalarView<MemSpace> c_{"Isph::Species::c", 0}, laplacian_, rows_, known_, zero_;
  ColumnsView b_, x_;
  IterationCount iterations_;
  int n_owned_ = 0, fluid_ = 0, next_sample_ = 0;
  double mass0_ = 0.0, sigma0_ = 0.0;
  mutable MixingSums last_;
  std::vector<std::pair<double, double>> history_;
};

}  // namespace Isph
